// "picopilot hospital [CABINET...]": the hospital challenge in the built-in simulator. With no
// arguments at all this is picopilot's main job: the shipped demo scenario in real time, with a
// live view where a display exists and a picture of the run at the end.
#include <cstdio>
#include <cstdlib>

#include "app/run_common.hpp"
#include "map/map.hpp"

namespace pp::app {
namespace {

constexpr const char* kDemoScenario = "scenarios/hospital_demo.yaml";

Result<std::vector<int>> parse_cabinets(const std::vector<std::string>& words) {
  std::vector<int> out;
  for (const std::string& w : words) {
    char* end = nullptr;
    const long v = std::strtol(w.c_str(), &end, 10);
    if (w.empty() || *end != '\0' || v < 0 || v > 1000) {
      return Error{"CABINET: expected a cabinet number (0, 1, ...), got '" + w + "'"};
    }
    out.push_back(static_cast<int>(v));
  }
  return out;
}

int run_hospital(const Args& args) {
  auto cabinets = parse_cabinets(args.positionals());
  if (!cabinets) {
    std::fprintf(stderr, "picopilot hospital: %s\n", cabinets.error().c_str());
    return kExitUsage;
  }
  const std::string file = args.value_or("--scenario", maps_dir() + "/" + kDemoScenario);
  auto scenario = load_scenario_arg(args, file);
  if (!scenario) {
    std::fprintf(stderr, "picopilot hospital: %s\n", scenario.error().c_str());
    return kExitUsage;
  }
  if (scenario->mission != scenario::Mission::hospital) {
    std::fprintf(stderr, "picopilot hospital: %s: key 'mission': expected hospital, got '%s'\n", file.c_str(),
                 scenario::mission_name(scenario->mission).c_str());
    return kExitUsage;
  }
  map::Map map;
  if (auto map_file = args.value("--map")) {
    auto m = map::load_map(*map_file, args.value_or("--map-side", ""));
    if (!m) {
      std::fprintf(stderr, "picopilot hospital: %s\n", m.error().c_str());
      return kExitUsage;
    }
    map = *m;
    scenario->map_path = *map_file;
    scenario->map_side_path = args.value_or("--map-side", "");
    // The scenario's objects belong to its own map; on another map only the mission remains.
    scenario->boxes.clear();
    scenario->actors.clear();
    scenario->people.clear();
    scenario->doors.clear();
    scenario->faults.clear();
    scenario->random_start = true;
  } else {
    auto m = map::load_map(scenario->map_path, scenario->map_side_path);
    if (!m) {
      std::fprintf(stderr, "picopilot hospital: %s\n", m.error().c_str());
      return kExitUsage;
    }
    map = *m;
  }
  if (!cabinets->empty()) scenario->cabinets = *cabinets;
  for (std::size_t i = 0; i < scenario->cabinets.size(); ++i) {
    const int c = scenario->cabinets[i];
    if (c >= static_cast<int>(map.cabinets.size())) {
      std::fprintf(stderr, "picopilot hospital: CABINET %d does not exist (%s has 0..%d)\n", c,
                   scenario->map_path.c_str(), static_cast<int>(map.cabinets.size()) - 1);
      return kExitUsage;
    }
  }
  system::RunOptions options;
  // The main job's defaults: real time, a picture in out/, a live view where a display exists.
  options.clocking = system::Clocking::realtime;
  options.record_dir = "out";
  options.view = std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr;
  return run_and_judge(args, *scenario, options, &map);
}

std::vector<OptionSpec> hospital_options() {
  std::vector<OptionSpec> o = {
      {"--scenario", "F", "the world: boxes, people, doors, start (default maps/scenarios/hospital_demo.yaml)", {}},
      {"--map", "F", "another hospital map (course JSON, or map_server YAML); start random in its start_area", {}},
      {"--map-side", "F", "the side file of a grid --map (cabinets, doors, start area)", {}},
  };
  for (const OptionSpec& r : run_options()) o.push_back(r);
  return o;
}

const bool registered = register_command({
    "hospital",
    "visit hospital cabinets in the given order (the hospital challenge; the default)",
    "Localizes from the start area (waits for convergence), then visits CABINET... in order\n"
    "around unknown boxes, moving objects and doors that close, and says \"I arrived at cabinet N\"\n"
    "in front of each. Prints every decision state. Without CABINET the scenario's order is used.\n"
    "Defaults: real time (--lockstep: as fast as the CPU allows), a picture in out/run.png\n"
    "(--record DIR elsewhere), a live view where a display exists.\n"
    "Exit status: 0 all visited, 1 failed (the referee says why), 2 bad input.",
    hospital_options(),
    "[CABINET...]",
    run_hospital,
    2,
});

}  // namespace
}  // namespace pp::app
