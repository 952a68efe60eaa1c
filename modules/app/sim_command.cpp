// "picopilot sim SCENARIO": the scenario's world (simulator, safety monitor, perception, referee)
// without picopilot's own controller, for a program outside picopilot that drives the robot over
// the bus, above all a course team's emc program built against libemc-framework (modules/emc).
#include <cstdio>
#include <string>

#include "app/run_common.hpp"

namespace pp::app {
namespace {

int run_sim(const Args& args) {
  if (args.positionals().size() != 1) {
    std::fprintf(stderr, "picopilot sim: expected one SCENARIO.yaml (see picopilot sim --help)\n");
    return kExitUsage;
  }
  auto scenario = load_scenario_arg(args, args.positionals()[0]);
  if (!scenario) {
    std::fprintf(stderr, "picopilot sim: %s\n", scenario.error().c_str());
    return kExitUsage;
  }
  system::RunOptions options;
  options.external_controller = true;  // the program publishes control/cmd
  options.wait_for_controller = true;  // the clock starts when it connects
  return run_and_judge(args, *scenario, options);
}

// The common run options, but no --lockstep: an outside program runs on the real clock.
std::vector<OptionSpec> sim_options() {
  std::vector<OptionSpec> o;
  for (const OptionSpec& r : run_options()) {
    if (r.name == "--lockstep") continue;
    if (r.name == "--realtime") {
      o.push_back({r.name, "", "real clock, every task on its own thread (the default, and the only clock here)", {}});
      continue;
    }
    o.push_back(r);
  }
  return o;
}

const bool registered = register_command({
    "sim",
    "simulate a scenario's world for an outside program (a course emc program) to drive",
    "Starts the simulator, the safety monitor, perception and the referee for SCENARIO.yaml, but\n"
    "not picopilot's controller, and waits for a program to connect to the bus: a course program\n"
    "built against libemc-framework (emc::IO) connects when it creates its IO. The run's clock\n"
    "starts then. The program's base references pass through the safety monitor (limits, the\n"
    "5 cm stop); speak() is printed as 'Pico says: ...' and judged by the referee with the true\n"
    "pose; sendOpendoorRequest() opens a closed door the robot stands in front of.\n"
    "The run ends when the program ends (its IO is destroyed), at the scenario's time_limit_s, or\n"
    "on Ctrl-C; then the referee's verdict is printed (and written with --report).\n"
    "Exit status: 0 success, 1 the run failed (e.g. a collision), 2 bad input.",
    sim_options(),
    "SCENARIO.yaml",
    run_sim,
});

}  // namespace
}  // namespace pp::app
