// "picopilot drive SCENARIO --cmd VX,VY,W --duration S": a constant request (or a short sequence of
// them) through the normal command path (control/cmd -> safety monitor -> base), for teleoperation and
// safety testing.
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "app/run_common.hpp"

namespace pp::app {
namespace {

// "VX,VY,W" or "VX,VY,W/S"; without /S the step lasts default_s.
Result<nodes::TeleopStep> parse_step(const std::string& text, double default_s) {
  nodes::TeleopStep step;
  step.duration_s = default_s;
  char a = 0, b = 0, slash = 0;
  std::istringstream in(text);
  bool ok = static_cast<bool>(in >> step.vx >> a >> step.vy >> b >> step.w) && a == ',' && b == ',';
  if (ok && !in.eof()) ok = static_cast<bool>(in >> slash >> step.duration_s) && slash == '/' && in.eof();
  if (!ok) {
    return Error{"--cmd: expected VX,VY,W[/S] in m/s, m/s, rad/s and seconds (e.g. 0.5,0,0 or 0,0,1.2/2.6), got '" +
                 text + "'"};
  }
  if (!(step.duration_s >= 0.0 && step.duration_s <= 3600.0)) {
    return Error{"--cmd: the duration of '" + text + "' must be in 0..3600 s"};
  }
  return step;
}

// Steps separated by ';', e.g. "0,0,1.2/2.6;-0.5,0,0/6".
Result<nodes::TeleopCommand> parse_cmd(const std::string& text, double default_s) {
  nodes::TeleopCommand c;
  std::vector<nodes::TeleopStep> steps;
  std::string::size_type from = 0;
  while (true) {
    const std::string::size_type end = text.find(';', from);
    auto step = parse_step(text.substr(from, end == std::string::npos ? std::string::npos : end - from), default_s);
    if (!step) return Error{step.error()};
    steps.push_back(*step);
    if (end == std::string::npos) break;
    from = end + 1;
  }
  if (steps.size() > 1 + nodes::TeleopCommand::kMaxNext) {
    return Error{"--cmd: at most " + std::to_string(1 + nodes::TeleopCommand::kMaxNext) + " steps, got " +
                 std::to_string(steps.size())};
  }
  c.vx = steps[0].vx;
  c.vy = steps[0].vy;
  c.w = steps[0].w;
  c.duration_s = steps[0].duration_s;
  for (std::size_t i = 1; i < steps.size(); ++i) c.next[c.next_count++] = steps[i];
  return c;
}

int run_drive(const Args& args) {
  if (args.positionals().size() != 1) {
    std::fprintf(stderr, "picopilot drive: expected one SCENARIO.yaml (see picopilot drive --help)\n");
    return kExitUsage;
  }
  auto duration = args.number("--duration", 5.0, 0.0, 3600.0);
  auto cmd = parse_cmd(args.value_or("--cmd", ""), duration ? *duration : 5.0);
  auto scenario = load_scenario_arg(args, args.positionals()[0]);
  for (const std::string* e :
       {cmd ? nullptr : &cmd.error(), duration ? nullptr : &duration.error(), scenario ? nullptr : &scenario.error()}) {
    if (e != nullptr) {
      std::fprintf(stderr, "picopilot drive: %s\n", e->c_str());
      return kExitUsage;
    }
  }
  system::RunOptions options;
  options.teleop = *cmd;
  return run_and_judge(args, *scenario, options);
}

std::vector<OptionSpec> drive_options() {
  std::vector<OptionSpec> o = {
      {"--cmd",
       "VX,VY,W[/S][;...]",
       "the request (m/s forward, m/s left, rad/s ccw), or up to 16 steps each held /S s: '0,0,1.2/2.6;-0.3,0,0/6'",
       {}},
      {"--duration", "S", "how long a step without /S lasts (default 5); after the last step, zero", {}},
  };
  for (const OptionSpec& r : run_options()) o.push_back(r);
  return o;
}

const bool registered = register_command({
    "drive",
    "send a constant velocity request through the safety monitor (teleop, testing)",
    "Runs the scenario's world with the safety monitor and perception, and requests the constant\n"
    "twist --cmd for --duration seconds (or its steps in turn), then zero, on the normal command path: the safety\n"
    "monitor limits it (speed, acceleration, the 5 cm stop) like any controller's request.\n"
    "Localization starts from the scenario's start pose, as an operator would tell it.\n"
    "The referee's report says how close the robot came to anything.",
    drive_options(),
    "SCENARIO.yaml",
    run_drive,
});

}  // namespace
}  // namespace pp::app
