// Writes scenario files, for `picopilot gen escape`: the text parse_scenario reads back exactly.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scenario/scenario.hpp"

namespace pp::scenario {
namespace {

// The shortest decimal text that reads back as the same double.
std::string exact(double v) {
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// A double-quoted YAML string.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string fault_kind_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::laser_dropout:
      return "laser_dropout";
    case FaultKind::frozen_scan:
      return "frozen_scan";
    case FaultKind::bad_ranges:
      return "bad_ranges";
    case FaultKind::odom_jump:
      return "odom_jump";
    case FaultKind::wheel_slip:
      return "wheel_slip";
    case FaultKind::controller_stall:
      return "controller_stall";
    case FaultKind::controller_kill:
      return "controller_kill";
    case FaultKind::absurd_command:
      return "absurd_command";
    case FaultKind::person_in_front:
      return "person_in_front";
    case FaultKind::box_in_path:
      return "box_in_path";
    case FaultKind::clock_jump:
      return "clock_jump";
    case FaultKind::kidnap:
      return "kidnap";
  }
  return "?";
}

Scenario escape_scenario(const std::string& source, const std::string& map_path, const Segment& finish_line,
                         const Pose2& start, uint64_t seed, double time_limit_s) {
  Scenario s;
  s.source = source;
  s.map_path = map_path;
  s.mission = Mission::escape;
  s.start = start;
  s.finish_line = finish_line;
  s.seed = seed;
  s.time_limit_s = time_limit_s;
  return s;
}

std::string escape_scenario_yaml(const std::string& map_ref, const Segment& finish_line, const Pose2& start,
                                 uint64_t seed, double time_limit_s, const std::vector<Box>& boxes) {
  std::string out = "# Escape room run (written by picopilot).\n";
  out += "map: " + quoted(map_ref) + "\n";
  out += "mission: escape\n";
  out += "start: {x: " + exact(start.x) + ", y: " + exact(start.y) + ", theta: " + exact(start.theta) + "}\n";
  out += "finish_line: [[" + exact(finish_line.a.x) + ", " + exact(finish_line.a.y) + "], [" + exact(finish_line.b.x) +
         ", " + exact(finish_line.b.y) + "]]\n";
  out += "time_limit_s: " + exact(time_limit_s) + "\n";
  out += "seed: " + std::to_string(seed) + "\n";
  if (!boxes.empty()) {
    out += "boxes:\n";
    for (const Box& b : boxes) {
      out += "  - {x: " + exact(b.pose.x) + ", y: " + exact(b.pose.y) + ", theta: " + exact(b.pose.theta) +
             ", length: " + exact(b.length) + ", width: " + exact(b.width) + "}\n";
    }
  }
  return out;
}

}  // namespace pp::scenario
