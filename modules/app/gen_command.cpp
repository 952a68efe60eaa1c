// "picopilot gen escape --seed N": writes a random escape room within the rules, and its scenario.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/cli.hpp"
#include "app/run_common.hpp"
#include "map/cluttered_room.hpp"
#include "map/escape_generator.hpp"
#include "map/map.hpp"
#include "scenario/scenario.hpp"

namespace pp::app {
namespace {

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out);
}

int run_gen(const Args& args) {
  if (args.positionals().size() != 1 || args.positionals()[0] != "escape") {
    std::fprintf(stderr, "picopilot gen: expected 'escape' (see picopilot gen --help)\n");
    return kExitUsage;
  }
  auto seed = seed_option(args, 1);
  if (!seed) {
    std::fprintf(stderr, "picopilot gen: %s\n", seed.error().c_str());
    return kExitUsage;
  }
  const auto n = static_cast<uint64_t>(*seed);
  const std::string dir = args.value_or("--out", ".");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const bool cluttered = args.flag("--cluttered");
  const std::string stem = std::string(cluttered ? "escape_cluttered_seed_" : "escape_seed_") + std::to_string(n);
  const std::string map_path = dir + "/" + stem + ".json";
  const std::string scenario_path = dir + "/" + stem + ".yaml";
  map::Map map;
  Segment finish;
  Pose2 start;
  std::vector<scenario::Box> boxes;
  char summary[160];
  if (cluttered) {
    const map::ClutteredRoom room = map::generate_cluttered_room(n);
    map = room.map;
    finish = room.finish_line;
    start = room.start;
    for (const Pose2& b : room.boxes) boxes.push_back({b, map::kBoxSide, map::kBoxSide});
    std::snprintf(summary, sizeof summary,
                  "room %.2f x %.2f m with an alcove and %zu boxes, corridor %.2f m wide: %.2f m out, then %s "
                  "for %.2f m to the finish line",
                  room.room_width, room.room_height, room.boxes.size(), room.corridor_width, room.first_leg,
                  room.turns_left ? "left" : "right", room.second_leg);
  } else {
    const map::GeneratedRoom room = map::generate_escape_room(n);
    map = room.map;
    finish = room.finish_line;
    start = room.start;
    std::snprintf(summary, sizeof summary, "room %.2f x %.2f m, corridor %.2f m wide and %.2f m long", room.room_width,
                  room.room_height, room.corridor_width, room.corridor_length);
  }
  if (ec || !write_file(map_path, map::to_json(map)) ||
      !write_file(scenario_path, scenario::escape_scenario_yaml(stem + ".json", finish, start, n, 300.0, boxes))) {
    std::fprintf(stderr, "picopilot gen: cannot write into %s\n", dir.c_str());
    return kExitFailure;
  }
  std::printf("%s\n%s\n%s\n", summary, map_path.c_str(), scenario_path.c_str());
  return kExitOk;
}

const bool registered = register_command({
    "gen",
    "generate a random escape room within the challenge's rules",
    "picopilot gen escape --seed N [--out DIR] writes DIR/escape_seed_N.json (the map) and\n"
    "DIR/escape_seed_N.yaml (a scenario: start pose and finish line), the same for the same N:\n"
    "a room 3-6 m a side with one straight corridor 0.5-1.5 m wide, the finish line 3 m in.\n"
    "With --cluttered (DIR/escape_cluttered_seed_N.*): a room 3.5-6 m a side, turned and moved\n"
    "anywhere, with an alcove 0.7 m wide and 0.45 m deep in another wall, two 0.4 m boxes (in the\n"
    "scenario), and a corridor 0.6-1.2 m wide that runs 1.5-2.5 m out, turns 90 degrees and runs\n"
    "2-3 m on to the finish line (open 1 m beyond it).\n"
    "Run it with: picopilot run DIR/escape_seed_N.yaml",
    {
        {"--seed", "N", "which room (default 1)", {}},
        {"--out", "DIR", "where to write (default: the current directory)", {}},
        {"--cluttered", "", "a room with an alcove, two boxes and a bending corridor", {}},
    },
    "escape",
    run_gen,
});

}  // namespace
}  // namespace pp::app
