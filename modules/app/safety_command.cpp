// "picopilot safety SCENARIO": the robot side of the two-process setup (config/systemd): the base
// (the simulator, standing in for PICO's hardware), the safety monitor, the only writer of the base
// command, and the referee. The controller runs in its own process (`picopilot controller`), so
// when it crashes or is killed this process keeps running and brings the robot to a stop.
#include <cstdio>

#include "app/run_common.hpp"

namespace pp::app {
namespace {

int run_safety(const Args& args) {
  auto scenario = scenario_positional(args);
  if (!scenario) return kExitUsage;
  system::RunOptions options;
  options.part = system::Part::base;
  return run_and_judge(args, *scenario, options);
}

const bool registered = register_command({
    "safety",
    "the base and the safety monitor as their own process (two-process setup, with `controller`)",
    "Runs SCENARIO.yaml's base (the simulator), the safety monitor and the referee, connected to\n"
    "an external RouDi (iox-roudi -c config/roudi.toml), in real time. picopilot's controller runs\n"
    "in another process: `picopilot controller SCENARIO.yaml`, started after this one. Without a\n"
    "controller, or when it stalls, crashes or is killed, the safety monitor stops the robot (no\n"
    "request for safety.command_max_age, heartbeats missing) and lets it move again once a\n"
    "controller is back. Ends when the mission ends, at the scenario's time_limit_s or on\n"
    "SIGINT/SIGTERM, and prints the referee's verdict. Under systemd (config/systemd) it reports\n"
    "READY=1 and WATCHDOG=1 (only while every thread runs).\n"
    "Exit status: 0 success, 1 the run failed or no RouDi runs, 2 bad input.",
    realtime_run_options(),
    "SCENARIO.yaml",
    run_safety,
});

}  // namespace
}  // namespace pp::app
