// "picopilot escape": the escape room challenge in the built-in simulator, from the laser alone.
// The room is a scenario file, a map with a finish line, or a room generated from a seed.
#include <cstdio>
#include <sstream>

#include "app/run_common.hpp"
#include "map/cluttered_room.hpp"
#include "map/escape_generator.hpp"
#include "map/map.hpp"
#include "mission/escape_mission.hpp"

namespace pp::app {
namespace {

Result<Segment> parse_segment(const std::string& text) {
  Segment s;
  char c1 = 0, c2 = 0, c3 = 0;
  std::istringstream in(text);
  if (!(in >> s.a.x >> c1 >> s.a.y >> c2 >> s.b.x >> c3 >> s.b.y) || c1 != ',' || c2 != ',' || c3 != ',' || !in.eof()) {
    return Error{"--finish: expected X1,Y1,X2,Y2 in metres (map frame), got '" + text + "'"};
  }
  return s;
}

// The scenario this invocation describes, and the map it runs on.
Result<scenario::Scenario> escape_scenario_for(const Args& args, map::Map& map_out) {
  if (auto file = args.value("--scenario")) {
    auto s = load_scenario_arg(args, *file);
    if (s && s->mission != scenario::Mission::escape) {
      return Error{*file + ": key 'mission': picopilot escape needs an escape scenario, got '" +
                   scenario::mission_name(s->mission) + "'"};
    }
    return s;
  }
  auto seed = seed_option(args, 1);
  if (!seed) return Error{seed.error()};
  if (auto file = args.value("--map")) {
    auto finish = parse_segment(args.value_or("--finish", ""));
    if (!finish) return Error{"--map needs --finish: " + finish.error()};
    auto m = map::load_map(*file);
    if (!m) return Error{m.error()};
    if (!m->start_area) return Error{*file + ": an escape map needs a start_area for a random start"};
    scenario::Scenario s = scenario::escape_scenario(*file, *file, *finish, {}, static_cast<uint64_t>(*seed));
    s.random_start = true;
    map_out = *m;
    return s;
  }
  const auto n = static_cast<uint64_t>(*seed);
  if (args.flag("--cluttered")) {
    const map::ClutteredRoom room = map::generate_cluttered_room(n);
    map_out = room.map;
    const std::string name = "generated cluttered escape room (seed " + std::to_string(n) + ")";
    scenario::Scenario s = scenario::escape_scenario(name, name, room.finish_line, room.start, n);
    for (const Pose2& b : room.boxes) s.boxes.push_back({b, map::kBoxSide, map::kBoxSide});
    return s;
  }
  const map::GeneratedRoom room = map::generate_escape_room(n);
  map_out = room.map;
  const std::string name = "generated escape room (seed " + std::to_string(static_cast<uint64_t>(*seed)) + ")";
  return scenario::escape_scenario(name, name, room.finish_line, room.start, static_cast<uint64_t>(*seed));
}

int run_escape(const Args& args) {
  map::Map map;
  auto scenario = escape_scenario_for(args, map);
  if (!scenario) {
    std::fprintf(stderr, "picopilot escape: %s\n", scenario.error().c_str());
    return kExitUsage;
  }
  system::RunOptions options;
  if (auto strategy = args.value("--strategy")) {
    auto s = mission::parse_escape_strategy(*strategy);
    if (!s) {
      std::fprintf(stderr, "picopilot escape: --strategy: %s\n", s.error().c_str());
      return kExitUsage;
    }
    options.escape_strategy = *s;
  }
  return run_and_judge(args, *scenario, options, map.points.empty() ? nullptr : &map);
}

std::vector<OptionSpec> escape_options() {
  std::vector<OptionSpec> o = {
      {"--scenario", "F", "an escape scenario file (map, start, finish line)", {}},
      {"--map", "F", "an escape room map; the start is random in its start_area (needs --finish)", {}},
      {"--finish", "X1,Y1,X2,Y2", "with --map: the finish line the referee judges against", {}},
      {"--cluttered",
       "",
       "without a file: a generated room with an alcove, two boxes and a bending corridor (gen escape --help)",
       {}},
      {"--strategy", "S", "gap (default: find the exit as a gap in the wall) or wall-follow", {"gap", "wall-follow"}},
  };
  for (const OptionSpec& r : run_options()) o.push_back(r);
  return o;
}

const bool registered = register_command({
    "escape",
    "escape a room of unknown size from the laser alone (the escape room challenge)",
    "Without --scenario or --map, runs a room generated from --seed (default 1) within the\n"
    "challenge's rules: 3-6 m a side, one corridor 0.5-1.5 m wide, finish line 3 m in; with\n"
    "--cluttered, one with an alcove, two boxes and a corridor with a 90-degree bend.\n"
    "The controller uses no map: the map is only the simulator's world. It looks through each\n"
    "opening it sees (one with a wall close behind it is a dead end, remembered), goes round\n"
    "boxes, drives the exit corridor's centre line, bends included, and stops once the whole\n"
    "robot is past the finish line (3.5 m into the corridor's last leg, or where its walls end).\n"
    "Exit status: 0 escaped, 1 failed (the reason is printed), 2 bad input.",
    escape_options(),
    "",
    run_escape,
});

}  // namespace
}  // namespace pp::app
