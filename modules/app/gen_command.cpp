// "picopilot gen escape --seed N": writes a random escape room within the rules, and its scenario.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/cli.hpp"
#include "app/run_common.hpp"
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
  const std::string stem = "escape_seed_" + std::to_string(n);
  const std::string map_path = dir + "/" + stem + ".json";
  const std::string scenario_path = dir + "/" + stem + ".yaml";
  const map::GeneratedRoom room = map::generate_escape_room(n);
  if (ec || !write_file(map_path, map::to_json(room.map)) ||
      !write_file(scenario_path, scenario::escape_scenario_yaml(stem + ".json", room.finish_line,
                                                                room.start, n))) {
    std::fprintf(stderr, "picopilot gen: cannot write into %s\n", dir.c_str());
    return kExitFailure;
  }
  std::printf("room %.2f x %.2f m, corridor %.2f m wide and %.2f m long\n%s\n%s\n", room.room_width,
              room.room_height, room.corridor_width, room.corridor_length, map_path.c_str(),
              scenario_path.c_str());
  return kExitOk;
}

const bool registered = register_command({
    "gen",
    "generate a random escape room within the challenge's rules",
    "picopilot gen escape --seed N [--out DIR] writes DIR/escape_seed_N.json (the map) and\n"
    "DIR/escape_seed_N.yaml (a scenario: start pose and finish line), the same for the same N.\n"
    "Run it with: picopilot run DIR/escape_seed_N.yaml",
    {
        {"--seed", "N", "which room (default 1)", {}},
        {"--out", "DIR", "where to write (default: the current directory)", {}},
    },
    "escape",
    run_gen,
});

}  // namespace
}  // namespace pp::app
