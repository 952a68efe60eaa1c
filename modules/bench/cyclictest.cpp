// popen(cyclictest) and a line parser for its histogram and summary lines.
#include "bench/cyclictest.hpp"

#include <unistd.h>

#include <cstdio>
#include <sstream>

namespace pp::bench {

namespace {
bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The number after the colon of "# Name: 000123" (first value when several follow).
bool value_after_colon(const std::string& line, double& out) {
  const auto colon = line.find(':');
  if (colon == std::string::npos) return false;
  std::istringstream in(line.substr(colon + 1));
  return static_cast<bool>(in >> out);
}
}  // namespace

Result<CyclictestOutput> parse_cyclictest(const std::string& text) {
  CyclictestOutput out;
  std::istringstream in(text);
  std::string line;
  bool have_total = false, have_max = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    double v = 0.0;
    if (line[0] == '#') {
      if (starts_with(line, "# Total:") && value_after_colon(line, v)) {
        out.total = static_cast<uint64_t>(v);
        have_total = true;
      } else if (starts_with(line, "# Min Latencies:") && value_after_colon(line, v)) {
        out.min_us = v;
      } else if (starts_with(line, "# Avg Latencies:") && value_after_colon(line, v)) {
        out.avg_us = v;
      } else if (starts_with(line, "# Max Latencies:") && value_after_colon(line, v)) {
        out.max_us = v;
        have_max = true;
      } else if (starts_with(line, "# Histogram Overflows:") && value_after_colon(line, v)) {
        out.overflows = static_cast<uint64_t>(v);
      }
      continue;
    }
    std::istringstream row(line);
    long long value = 0;
    unsigned long long count = 0;
    if (row >> value >> count) {
      const double lo = static_cast<double>(value);
      out.bins.push_back({lo, lo + 1.0, static_cast<uint64_t>(count)});
    }
  }
  if (out.bins.empty()) return Error{"cyclictest printed no histogram (expected lines 'VALUE COUNT' from -h)"};
  if (!have_total || !have_max) return Error{"cyclictest printed no '# Total:' / '# Max Latencies:' summary"};
  return out;
}

std::string cyclictest_command(const CyclictestOptions& o) {
  return o.path + " -m -p " + std::to_string(o.priority) + " -i " + std::to_string(o.interval_us) + " -l " +
         std::to_string(o.loops) + " -q -h " + std::to_string(o.histogram_max_us);
}

Result<CyclictestOutput> run_cyclictest(const CyclictestOptions& o) {
  if (access(o.path.c_str(), X_OK) != 0) return Error{o.path + " not found (install rt-tests)"};
  const std::string cmd = cyclictest_command(o) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return Error{"cannot run " + cmd};
  std::string text;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  const int status = pclose(p);
  if (status != 0) {
    const std::string tail = text.size() > 400 ? text.substr(text.size() - 400) : text;
    return Error{"'" + cyclictest_command(o) + "' failed (status " + std::to_string(status) + "): " + tail};
  }
  return parse_cyclictest(text);
}

}  // namespace pp::bench
