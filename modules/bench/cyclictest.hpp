// Running rt-tests' cyclictest and reading its histogram (-h), so its wake-up latencies can be
// set beside the project's own periodic thread at the same priority and interval.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/samples.hpp"
#include "core/result.hpp"

namespace pp::bench {

struct CyclictestOutput {
  std::vector<Bin> bins;   // 1 us bins [v, v + 1) for every value line of the histogram
  uint64_t total = 0;      // "# Total:"
  uint64_t overflows = 0;  // "# Histogram Overflows:" (values above the histogram's range)
  double min_us = 0.0, avg_us = 0.0, max_us = 0.0;
};

// Parses the output of `cyclictest -q -h MAX` with one thread. Errors name what is missing.
Result<CyclictestOutput> parse_cyclictest(const std::string& text);

struct CyclictestOptions {
  std::string path = "/usr/bin/cyclictest";
  int priority = 80;
  int interval_us = 1000;
  std::size_t loops = 10000;
  int histogram_max_us = 20000;
};

// The command line run: cyclictest -m -p P -i I -l N -q -h MAX
std::string cyclictest_command(const CyclictestOptions& options);
// Runs it (blocking, about loops * interval) and parses the output; an error if it is missing,
// fails or prints no histogram.
Result<CyclictestOutput> run_cyclictest(const CyclictestOptions& options);

}  // namespace pp::bench
