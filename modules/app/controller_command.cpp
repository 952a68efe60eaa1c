// "picopilot controller SCENARIO": the controller side of the two-process setup (config/systemd):
// sensing, localization, obstacles, planning, control and the mission, sending requests to the
// safety monitor of `picopilot safety`. May be killed and started again at any time: it localizes
// afresh (globally, when the robot is no longer in the start area) and starts the mission over.
#include <cstdio>

#include "app/run_common.hpp"

namespace pp::app {
namespace {

int run_controller(const Args& args) {
  auto scenario = scenario_positional(args);
  if (!scenario) return kExitUsage;
  system::RunOptions options;
  options.part = system::Part::controller;
  return run_and_judge(args, *scenario, options);
}

const bool registered = register_command({
    "controller",
    "the controller as its own process, beside `picopilot safety` (two-process setup)",
    "Runs sensing, localization, obstacles, planning, control and SCENARIO.yaml's mission (its map\n"
    "and cabinets), connected to an external RouDi, in real time. Its requests go to the safety\n"
    "monitor of `picopilot safety SCENARIO.yaml`, which must run first (it owns the base). Ends\n"
    "when the mission ends or on SIGINT/SIGTERM. Under systemd it reports READY=1 and WATCHDOG=1.\n"
    "Exit status: 0 the mission succeeded, 1 it did not (or no RouDi runs), 2 bad input.",
    {{"--seed", "N", "override the scenario's seed", {}}, {"--quiet", "", "no progress lines and no health table", {}}},
    "SCENARIO.yaml",
    run_controller,
});

}  // namespace
}  // namespace pp::app
