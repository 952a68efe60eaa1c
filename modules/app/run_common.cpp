// The shared body of the simulated-run subcommands.
#include "app/run_common.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/app_config.hpp"
#include "app/data_paths.hpp"
#include "app/signals.hpp"
#include "map/map.hpp"
#include "referee/report_json.hpp"
#include "ros_link/robot_profile.hpp"
#include "rt/log.hpp"
#include "sim/world.hpp"

namespace pp::app {

std::vector<OptionSpec> run_options() {
  return {
      {"--lockstep", "", "simulated clock, as fast as the CPU allows, deterministic (default but for hospital)", {}},
      {"--realtime", "", "real clock: every task on its own SCHED_FIFO thread", {}},
      {"--report", "F", "write the referee's report as JSON to F", {}},
      {"--record", "DIR", "write a picture of the run (DIR/run.png) into DIR", {}},
      {"--video", "", "with --record: also a video of the run (DIR/run.avi)", {}},
      {"--view", "", "show the run live in a window (needs a display)", {}},
      {"--seed", "N", "override the scenario's seed", {}},
      {"--quiet", "", "no progress lines and no health table", {}},
      {"--base",
       "B",
       "sim: the built-in simulator (default, base.kind); ros: the robot over ROS 1 at ROS_MASTER_URI",
       {"sim", "ros"}},
      {"--robot", "F", "with --base ros: the robot profile (default base.robot, config/robots/pico.yaml)", {}},
  };
}

std::vector<OptionSpec> realtime_run_options() {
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

std::string maps_dir() { return data_dir() + "/maps"; }

std::string robot_profile_path(const Args& args, const std::string& config_path, const std::string& configured) {
  if (auto given = args.value("--robot")) return *given;
  const std::filesystem::path p(configured);
  if (p.is_absolute()) return configured;
  return (std::filesystem::path(config_path).parent_path() / p).string();
}

Result<uint64_t> seed_option(const Args& args, uint64_t fallback) {
  const auto given = args.value("--seed");
  if (!given) return fallback;
  // The scenario's own range: strtoull would wrap "-1" and saturate a number past 2^64-1.
  const auto v = scenario::parse_seed(*given);
  if (!v) return Error{"--seed must be an integer from 0 to 2^64-1, got '" + *given + "'"};
  return *v;
}

Result<scenario::Scenario> load_scenario_arg(const Args& args, const std::string& path) {
  auto s = scenario::load_scenario(path, maps_dir());
  if (!s) return s;
  if (args.value("--seed")) {
    auto seed = seed_option(args, s->seed);
    if (!seed) return Error{seed.error()};
    s->seed = *seed;
  }
  return s;
}

std::optional<scenario::Scenario> scenario_positional(const Args& args) {
  const char* command = args.command().c_str();
  if (args.positionals().size() != 1) {
    std::fprintf(stderr, "picopilot %s: expected one SCENARIO.yaml (see picopilot %s --help)\n", command, command);
    return std::nullopt;
  }
  auto scenario = load_scenario_arg(args, args.positionals()[0]);
  if (!scenario) {
    std::fprintf(stderr, "picopilot %s: %s\n", command, scenario.error().c_str());
    return std::nullopt;
  }
  return std::move(*scenario);
}

std::optional<std::string> check_outputs(const Args& args, const std::string& record_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (auto report = args.value("--report")) {
    const fs::path path(*report);
    const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    if (fs::is_directory(path, ec)) return "--report " + *report + ": is a folder; give a file name (e.g. report.json)";
    if (!fs::is_directory(folder, ec)) {
      return "--report " + *report + ": the folder " + folder.string() + " does not exist";
    }
    if (::access(folder.c_str(), W_OK) != 0) {
      return "--report " + *report + ": cannot write into " + folder.string() + " (" + std::strerror(errno) + ")";
    }
  }
  if (!record_dir.empty()) {
    if (fs::exists(record_dir, ec) && !fs::is_directory(record_dir, ec)) {
      return "--record " + record_dir + ": exists and is not a folder";
    }
    fs::create_directories(record_dir, ec);
    if (ec) return "--record " + record_dir + ": cannot make the folder (" + ec.message() + ")";
    if (::access(record_dir.c_str(), W_OK) != 0) {
      return "--record " + record_dir + ": cannot write into it (" + std::strerror(errno) + ")";
    }
  }
  return std::nullopt;
}

// Long on purpose: every run command's start-up, one check and one early exit per step (outputs,
// map, configuration, bus, run, report, picture), in the order a user meets their errors.
// NOLINTNEXTLINE(readability-function-size)
int run_and_judge(const Args& args, const scenario::Scenario& scenario, system::RunOptions options,
                  const map::Map* given_map) {
  const std::string config_path = args.value_or("--config", default_config_path());
  auto config = load_app_config(config_path);
  if (!config) {
    std::fprintf(stderr, "picopilot: %s\n", config.error().c_str());
    return kExitUsage;
  }
  Result<map::Map> map =
      given_map ? Result<map::Map>(*given_map) : map::load_map(scenario.map_path, scenario.map_side_path);
  if (!map) {
    std::fprintf(stderr, "picopilot: %s\n", map.error().c_str());
    return kExitUsage;
  }
  if (args.flag("--lockstep") && args.flag("--realtime")) {
    std::fprintf(stderr, "picopilot %s: --lockstep and --realtime exclude each other\n", args.command().c_str());
    return kExitUsage;
  }
  // The robot over ROS: real time only, and no pictures (they are drawn from a simulator's truth).
  if (args.value_or("--base", config->base.kind) == "ros") {
    const std::string& command = args.command();
    if (args.flag("--lockstep")) {
      std::fprintf(stderr,
                   "picopilot %s: --base ros runs on the real clock: lockstep has no meaning against a real robot\n",
                   command.c_str());
      return kExitUsage;
    }
    if (args.value("--record") || args.flag("--video") || args.flag("--view")) {
      std::fprintf(stderr,
                   "picopilot %s: --record, --video and --view draw the simulator's world; with --base ros, "
                   "record the run with rosbag and watch it in rviz (README, \"The robot over ROS\")\n",
                   command.c_str());
      return kExitUsage;
    }
    const std::string robot_path = robot_profile_path(args, config_path, config->base.robot);
    auto robot = ros_link::load_robot_profile(robot_path);
    if (!robot) {
      std::fprintf(stderr, "picopilot %s: %s\n", command.c_str(), robot.error().c_str());
      return kExitUsage;
    }
    options.base = system::BaseKind::ros;
    options.robot = *robot;
    options.clocking = system::Clocking::realtime;
    options.record_dir.clear();
    options.view = false;
  } else if (args.value("--robot")) {
    std::fprintf(stderr, "picopilot %s: --robot needs --base ros\n", args.command().c_str());
    return kExitUsage;
  }
  // `options` holds the subcommand's defaults; the flags given override them.
  if (args.flag("--realtime")) options.clocking = system::Clocking::realtime;
  if (args.flag("--lockstep")) options.clocking = system::Clocking::lockstep;
  // A program outside picopilot (picopilot sim) runs on the real clock: lockstep cannot pace it;
  // nor can it pace the other process of the two-process setup.
  const bool split = options.part != system::Part::all;
  if (options.external_controller || split) options.clocking = system::Clocking::realtime;
  options.record_dir = args.value_or("--record", options.record_dir);
  options.video = args.flag("--video");
  options.view = options.view || args.flag("--view");
  options.quiet = args.flag("--quiet");
  if (options.video && options.record_dir.empty()) {
    std::fprintf(stderr, "picopilot %s: --video needs --record DIR\n", args.command().c_str());
    return kExitUsage;
  }
  // Outputs and the world are checked before anything starts: a report path in a missing folder
  // would otherwise be found after the whole run, a start on a box as a collision at 0.000 s.
  system::Parameters parameters = system_parameters(*config);
  if (auto too_big = check_grids(*map, parameters)) {
    std::fprintf(stderr, "picopilot %s: %s: %s\n", args.command().c_str(), config_path.c_str(),
                 too_big->message.c_str());
    return kExitUsage;
  }
  if (options.base == system::BaseKind::sim && options.part != system::Part::controller) {
    auto world = sim::World::create(*map, scenario, parameters.sim);
    if (!world) {
      std::fprintf(stderr, "picopilot %s: %s\n", args.command().c_str(), world.error().c_str());
      return kExitUsage;
    }
  }
  if (auto bad = check_outputs(args, options.record_dir)) {
    std::fprintf(stderr, "picopilot %s: %s\n", args.command().c_str(), bad->c_str());
    return kExitUsage;
  }
  auto mode = rt::parse_bus_mode(args.value_or("--bus", config->bus.mode));
  if (split && *mode == rt::BusMode::embedded) {
    if (args.value("--bus")) {
      std::fprintf(stderr, "picopilot %s: runs beside another process and needs --bus external\n",
                   args.command().c_str());
      return kExitUsage;
    }
    mode = rt::BusMode::external;
  }
  // A whole run in lockstep talks to no other process: the in-process bus needs no RouDi, no
  // shared memory and no machine-wide lock. An explicit --bus still puts it on iceoryx (to watch
  // its topics from another process).
  if (!split && options.clocking == system::Clocking::lockstep && !args.value("--bus")) {
    mode = rt::BusMode::in_process;
  }

  install_stop_handlers();
  std::thread stop_watch([] {
    while (!stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    system::interrupt();
  });
  stop_watch.detach();

  rt::Logger::global().start();
  auto bus = rt::Bus::start(*mode, split ? "picopilot-" + args.command() : "picopilot");
  if (!bus) {
    std::fprintf(stderr, "picopilot: %s\n", bus.error().c_str());
    rt::Logger::global().stop();
    return kExitFailure;
  }
  if (options.base == system::BaseKind::ros && options.part != system::Part::controller) {
    std::printf("picopilot %s: %s mission, map %s, the robot '%s' over ROS at %s, real-time clock\n",
                args.command().c_str(), scenario::mission_name(scenario.mission).c_str(),
                scenario.map_path.empty() ? "none" : scenario.map_path.c_str(), options.robot.name.c_str(),
                std::getenv("ROS_MASTER_URI") ? std::getenv("ROS_MASTER_URI") : "http://localhost:11311");
  } else {
    std::printf("picopilot %s: %s, map %s, %s clock\n", args.command().c_str(), scenario.source.c_str(),
                scenario.map_path.c_str(),
                options.clocking == system::Clocking::lockstep ? "simulated (lockstep)" : "real-time");
  }
  std::fflush(stdout);
  auto report = system::run_scenario(**bus, scenario, *map, parameters, options);
  rt::Logger::global().stop();
  if (!report) {
    std::fprintf(stderr, "picopilot: %s\n", report.error().c_str());
    return kExitUsage;
  }
  if (options.part == system::Part::controller || options.base == system::BaseKind::ros) {
    std::printf("\nmission %s (%s)\n", report->success ? "succeeded" : "not completed",
                options.base == system::BaseKind::ros ? "a referee, if any, judges where the robot is simulated"
                                                      : "the referee runs in the safety process");
    if (stop_requested()) std::printf("stopped by signal\n");
    return report->success ? kExitOk : kExitFailure;
  }
  std::printf("\n%s\n", referee::summary(*report).c_str());
  if (auto path = args.value("--report")) {
    std::ofstream out(*path);
    out << referee::to_json(*report) << "\n";
    if (!out) {
      std::fprintf(stderr, "picopilot: cannot write the report to %s\n", path->c_str());
      return kExitFailure;
    }
    std::printf("report: %s\n", path->c_str());
  }
  if (stop_requested()) std::printf("stopped by signal\n");
  return report->success ? kExitOk : kExitFailure;
}

}  // namespace pp::app
