// "picopilot drive SCENARIO --cmd VX,VY,W --duration S": a constant request through the normal
// command path (control/cmd -> safety monitor -> base), for teleoperation and safety testing.
#include <cstdio>
#include <sstream>

#include "app/run_common.hpp"

namespace pp::app {
namespace {

Result<nodes::TeleopCommand> parse_cmd(const std::string& text) {
  nodes::TeleopCommand c;
  char a = 0, b = 0;
  std::istringstream in(text);
  if (!(in >> c.vx >> a >> c.vy >> b >> c.w) || a != ',' || b != ',' || !in.eof()) {
    return Error{"--cmd: expected VX,VY,W in m/s, m/s, rad/s (e.g. 0.5,0,0), got '" + text + "'"};
  }
  return c;
}

int run_drive(const Args& args) {
  if (args.positionals().size() != 1) {
    std::fprintf(stderr, "picopilot drive: expected one SCENARIO.yaml (see picopilot drive --help)\n");
    return kExitUsage;
  }
  auto cmd = parse_cmd(args.value_or("--cmd", ""));
  auto duration = args.number("--duration", 5.0, 0.0, 3600.0);
  auto scenario = load_scenario_arg(args, args.positionals()[0]);
  for (const std::string* e : {cmd ? nullptr : &cmd.error(), duration ? nullptr : &duration.error(),
                               scenario ? nullptr : &scenario.error()}) {
    if (e != nullptr) {
      std::fprintf(stderr, "picopilot drive: %s\n", e->c_str());
      return kExitUsage;
    }
  }
  cmd->duration_s = *duration;
  system::RunOptions options;
  options.teleop = *cmd;
  return run_and_judge(args, *scenario, options);
}

std::vector<OptionSpec> drive_options() {
  std::vector<OptionSpec> o = {
      {"--cmd", "VX,VY,W", "the request: m/s forward, m/s left, rad/s counter-clockwise", {}},
      {"--duration", "S", "request it for S seconds, then zero (default 5)", {}},
  };
  for (const OptionSpec& r : run_options()) o.push_back(r);
  return o;
}

const bool registered = register_command({
    "drive",
    "send a constant velocity request through the safety monitor (teleop, testing)",
    "Runs the scenario's world with the safety monitor and perception, and requests the constant\n"
    "twist --cmd for --duration seconds, then zero, on the normal command path: the safety\n"
    "monitor limits it (speed, acceleration, the 5 cm stop) like any controller's request.\n"
    "Localization starts from the scenario's start pose, as an operator would tell it.\n"
    "The referee's report says how close the robot came to anything.",
    drive_options(),
    "SCENARIO.yaml",
    run_drive,
});

}  // namespace
}  // namespace pp::app
