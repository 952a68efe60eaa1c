// "picopilot run SCENARIO": the scenario's mission in the built-in simulator.
#include <cstdio>

#include "app/run_common.hpp"

namespace pp::app {
namespace {

int run_run(const Args& args) {
  auto scenario = scenario_positional(args);
  if (!scenario) return kExitUsage;
  return run_and_judge(args, *scenario, {});
}

const bool registered = register_command({
    "run",
    "run a scenario's mission (hospital, escape or drive) in the built-in simulator",
    "Loads SCENARIO.yaml (format: maps/scenarios/README.md), starts the simulator, the safety\n"
    "monitor and the controller for the scenario's mission, and runs until the mission ends or\n"
    "time_limit_s. Prints the decision states, then the referee's verdict from ground truth.\n"
    "Exit status: 0 success, 1 the mission failed, 2 bad input.",
    run_options(),
    "SCENARIO.yaml",
    run_run,
});

}  // namespace
}  // namespace pp::app
