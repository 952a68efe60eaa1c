// The table, the JSON document and the machine description.
#include "bench/report.hpp"

#include <sys/utsname.h>
#include <unistd.h>

#include <ctime>
#include <fstream>

namespace pp::bench {

namespace {
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

// Few digits for small values, so 7.6 us and 1.11 ms both read well.
std::string number(double v) {
  char buf[32];
  if (v != 0.0 && v < 1.0)
    std::snprintf(buf, sizeof buf, "%.3f", v);
  else if (v < 10.0)
    std::snprintf(buf, sizeof buf, "%.2f", v);
  else if (v < 1000.0)
    std::snprintf(buf, sizeof buf, "%.1f", v);
  else
    std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

nlohmann::json summary_json(const Summary& s) {
  return {{"n", s.n},        {"min", s.min}, {"p50", s.p50},  {"p99", s.p99},
          {"p99_9", s.p999}, {"max", s.max}, {"mean", s.mean}};
}
}  // namespace

Ratio ratio(const std::string& key, const std::string& label, const Series& a, const Series& b) {
  Ratio r{key, label};
  if (b.summary.p50 > 0) r.p50 = a.summary.p50 / b.summary.p50;
  if (b.summary.p99 > 0) r.p99 = a.summary.p99 / b.summary.p99;
  return r;
}

nlohmann::json machine_info() {
  utsname u{};
  uname(&u);
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"nproc", sysconf(_SC_NPROCESSORS_ONLN)},
          {"cpu_model", cpu_model()},
          {"kernel", std::string(u.sysname) + " " + u.release},
          {"date", date}};
}

void print_section(std::FILE* out, const Section& section) {
  std::fprintf(out, "\n%s\n", section.title.c_str());
  std::fprintf(out, "  %-64s %7s %9s %9s %9s %9s  %s\n", "what", "n", "p50", "p99", "p99.9", "max", "unit");
  for (const Series& s : section.series) {
    const Summary& m = s.summary;
    std::string label = s.label;
    if (!s.note.empty()) label += " [" + s.note + "]";
    if (m.n == 0) {
      std::fprintf(out, "  %-64s %7s  (no samples)\n", label.c_str(), "0");
      continue;
    }
    std::fprintf(out, "  %-64s %7zu %9s %9s %9s %9s  %s\n", label.c_str(), m.n, number(m.p50).c_str(),
                 number(m.p99).c_str(), number(m.p999).c_str(), number(m.max).c_str(), s.unit.c_str());
  }
  for (const Ratio& r : section.ratios) {
    std::fprintf(out, "  %-64s %7s %9s %9s\n", ("ratio " + r.label).c_str(), "", number(r.p50).c_str(),
                 number(r.p99).c_str());
  }
  for (const std::string& n : section.notes) std::fprintf(out, "  note: %s\n", n.c_str());
  std::fflush(out);
}

nlohmann::json to_json(const Section& section, bool with_samples) {
  nlohmann::json series = nlohmann::json::object();
  for (const Series& s : section.series) {
    nlohmann::json j = summary_json(s.summary);
    j["label"] = s.label;
    j["unit"] = s.unit;
    if (!s.note.empty()) j["note"] = s.note;
    if (with_samples && !s.samples.empty()) j["samples"] = s.samples;
    if (!s.bins.empty()) {
      nlohmann::json bins = nlohmann::json::array();
      for (const Bin& b : s.bins) {
        if (b.count != 0) bins.push_back({b.lower, b.upper, b.count});
      }
      j["histogram"] = bins;  // [lower, upper, count], empty bins left out
      j["histogram_overflow"] = s.overflow;
    }
    series[s.key] = j;
  }
  nlohmann::json ratios = nlohmann::json::object();
  for (const Ratio& r : section.ratios) ratios[r.key] = {{"label", r.label}, {"p50", r.p50}, {"p99", r.p99}};
  return {{"title", section.title},
          {"series", series},
          {"ratios", ratios},
          {"notes", section.notes},
          {"info", section.info}};
}

nlohmann::json to_json(const std::vector<Section>& sections, bool with_samples) {
  nlohmann::json j = {{"machine", machine_info()}, {"sections", nlohmann::json::object()}};
  for (const Section& s : sections) j["sections"][s.name] = to_json(s, with_samples);
  return j;
}

}  // namespace pp::bench
