// The result of one benchmark group (bus, loop, e2e, modules): its series, the ratios between
// them, notes (scheduling fallbacks, missing tools, limits) and machine-readable extras.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/samples.hpp"

namespace pp::bench {

struct Ratio {
  std::string key;    // JSON key, e.g. "uds_over_iceoryx_p99"
  std::string label;  // e.g. "UDS / iceoryx"
  double p50 = 0.0;   // ratio of the p50s
  double p99 = 0.0;   // ratio of the p99s
};

struct Section {
  std::string name;  // bus, loop, e2e, modules
  std::string title;
  std::vector<Series> series;
  std::vector<Ratio> ratios;
  std::vector<std::string> notes;
  nlohmann::json info = nlohmann::json::object();  // settings and counters
  bool same_axis = false;  // plot: one x axis for every series (they are compared with each other)
};

// a / b of both p50 and p99 (0 where b is 0).
Ratio ratio(const std::string& key, const std::string& label, const Series& a, const Series& b);

// Progress lines for long runs ("bus: iceoryx 2000/5000"); the default prints to stderr.
using Progress = std::function<void(const std::string&)>;

}  // namespace pp::bench
