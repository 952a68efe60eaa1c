// What `picopilot-bench` and the perf/ executables print and write: a table per section, the
// JSON document, and one histogram plot (PNG, OpenCV) per section.
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/section.hpp"
#include "core/result.hpp"

namespace pp::bench {

// The machine: nproc, CPU model (/proc/cpuinfo), kernel (uname), date (UTC).
nlohmann::json machine_info();

void print_section(std::FILE* out, const Section& section);
nlohmann::json to_json(const Section& section, bool with_samples);
// {"machine": ..., "sections": {name: ...}}
nlohmann::json to_json(const std::vector<Section>& sections, bool with_samples);

// Writes DIR/bench_<name>.png: one log-count histogram panel per series, with its percentiles.
// Returns the path, or an error text.
Result<std::string> write_plot(const Section& section, const std::string& dir);

}  // namespace pp::bench
