// "picopilot ros-sim SCENARIO": the scenario's world as a stand-in PICO on ROS 1 (modules/ros_link
// ros_sim.hpp), for picopilot with --base ros or any ROS program written for PICO to drive.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/app_config.hpp"
#include "app/run_common.hpp"
#include "app/signals.hpp"
#include "referee/report_json.hpp"
#include "ros_link/ros_session.hpp"
#include "ros_link/ros_sim.hpp"

namespace pp::app {
namespace {

// Long on purpose: the command's start-up, one check and one early exit per step, in the order a
// user meets their errors.
// NOLINTNEXTLINE(readability-function-size)
int run_ros_sim(const Args& args) {
  auto scenario = scenario_positional(args);
  if (!scenario) return kExitUsage;
  const std::string config_path = args.value_or("--config", default_config_path());
  auto config = load_app_config(config_path);
  if (!config) {
    std::fprintf(stderr, "picopilot ros-sim: %s\n", config.error().c_str());
    return kExitUsage;
  }
  auto robot = ros_link::load_robot_profile(robot_profile_path(args, config_path, config->base.robot));
  auto map = map::load_map(scenario->map_path, scenario->map_side_path);
  for (const std::string* e : {robot ? nullptr : &robot.error(), map ? nullptr : &map.error()}) {
    if (e != nullptr) {
      std::fprintf(stderr, "picopilot ros-sim: %s\n", e->c_str());
      return kExitUsage;
    }
  }
  auto world = sim::World::create(*map, *scenario, config->sim);
  if (!world) {
    std::fprintf(stderr, "picopilot ros-sim: %s: %s\n", scenario->source.c_str(), world.error().c_str());
    return kExitUsage;
  }
  if (auto bad = check_outputs(args, "")) {  // --record is made below
    std::fprintf(stderr, "picopilot ros-sim: %s\n", bad->c_str());
    return kExitUsage;
  }
  ros_link::RosSimOptions options;
  options.quiet = args.flag("--quiet");
  options.latency_path = args.value_or("--latency", "");
  const std::string record_dir = args.value_or("--record", "");
  if (!record_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(record_dir, ec);
    if (ec) {
      std::fprintf(stderr, "picopilot ros-sim: --record %s: %s\n", record_dir.c_str(), ec.message().c_str());
      return kExitUsage;
    }
    record::Options r;
    r.title = "ros-sim  " + scenario::mission_name(scenario->mission) + "  " +
              std::filesystem::path(scenario->source).filename().string();
    r.finish_line = scenario->finish_line;
    r.cabinets = scenario->cabinets;
    options.record = r;
  }
  auto ros = ros_link::start_ros("pico_sim", 10.0);
  if (!ros) {
    std::fprintf(stderr, "picopilot ros-sim: %s\n", ros.error().c_str());
    return kExitFailure;
  }
  install_stop_handlers();
  ros_link::RosSim sim(*map, *scenario, std::move(*world), *robot, options);
  std::printf("picopilot ros-sim: %s as the robot '%s' on %s (%s, %s, %s); waiting for a base reference on %s\n",
              scenario->source.c_str(), robot->name.c_str(), ros_link::master_uri().c_str(),
              robot->topics.laser.c_str(), robot->topics.odom.c_str(), robot->topics.speak.c_str(),
              robot->topics.cmd_vel.c_str());
  std::fflush(stdout);
  std::atomic<bool> stop{false};
  std::thread stop_watch([&stop] {
    while (!stop_requested() && !stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    stop.store(true);
  });
  const referee::Report report = sim.run(stop);
  stop.store(true);
  stop_watch.join();
  std::printf("\n%s\n", referee::summary(report).c_str());
  int status = report.success ? kExitOk : kExitFailure;
  if (auto path = args.value("--report")) {
    std::ofstream out(*path);
    out << referee::to_json(report) << "\n";
    if (!out) {
      std::fprintf(stderr, "picopilot ros-sim: cannot write the report to %s\n", path->c_str());
      status = kExitFailure;
    } else {
      std::printf("report: %s\n", path->c_str());
    }
  }
  if (!record_dir.empty()) {
    auto png = sim.write_png(record_dir + "/run.png", report.success ? "success" : "FAILED");
    if (!png)
      std::fprintf(stderr, "picopilot ros-sim: %s\n", png.error().c_str());
    else
      std::printf("picture: %s\n", png.value().c_str());
  }
  ros_link::stop_ros();
  return status;
}

const bool registered = register_command({
    "ros-sim",
    "a stand-in PICO on ROS 1: the scenario's world behind the robot's ROS topics",
    "Simulates SCENARIO.yaml's world and publishes and subscribes exactly the robot profile's\n"
    "topics (default config/robots/pico.yaml: /pico/laser and /pico/odom at 30 Hz, 1000 beams over\n"
    "-2..2 rad; /pico/cmd_vel held until the next; /pico/open_door; /pico/speak, judged as an\n"
    "announcement) on the ROS master at ROS_MASTER_URI. picopilot --base ros, or any ROS program\n"
    "written for PICO, drives it. The clock starts with the first base reference. The run ends\n"
    "3 s after the referee judged the mission done, at the scenario's time_limit_s, or on\n"
    "SIGINT/SIGTERM; then the referee's verdict is printed (and written with --report).\n"
    "There is no safety monitor in here: like the robot, it obeys whatever reference it gets.\n"
    "Exit status: 0 success, 1 the run failed or no ROS master answered, 2 bad input.",
    {{"--report", "F", "write the referee's report as JSON to F", {}},
     {"--record", "DIR", "write a picture of the run (DIR/run.png) into DIR", {}},
     {"--robot", "F", "the robot profile (default base.robot, config/robots/pico.yaml)", {}},
     {"--seed", "N", "override the scenario's seed", {}},
     {"--latency", "F", "write, per scan, the microseconds from its publication to the next base reference to F", {}},
     {"--quiet", "", "no progress lines", {}}},
    "SCENARIO.yaml",
    run_ros_sim,
});

}  // namespace
}  // namespace pp::app
