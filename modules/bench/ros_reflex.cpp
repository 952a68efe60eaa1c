// The reflex over ROS: this process holds picopilot's ROS base and the safety monitor (woken by
// each scan, its own period set to 1 s, no controller: every command it sends answers one scan);
// the robot is `picopilot ros-sim`, a process of its own, which times each scan's publication and
// every Twist's arrival on its own clock (CLOCK_MONOTONIC) and writes the latencies to a file.
#include "bench/ros_reflex.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "bench/realtime.hpp"
#include "bench/samples.hpp"
#include "nodes/safety_node.hpp"
#include "ros_link/ros_base.hpp"
#include "ros_link/ros_session.hpp"
#include "rt/executor.hpp"

extern char** environ;

namespace pp::bench {
namespace {

// The executable this process runs (ros-sim is a subcommand of it).
std::string own_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("picopilot") : p.string();
}

pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

}  // namespace

void run_ros_reflex(rt::Bus& bus, const system::Parameters& parameters, const E2eOptions& o, const Progress& progress,
                    Section& s) {
  auto ros = ros_link::start_ros("picopilot_bench", 10.0);
  if (!ros) {
    s.notes.push_back("ros reflex: " + ros.error());
    return;
  }
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/picopilot_bench_ros_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string latency_file = dir + "/latency.txt", log = dir + "/ros_sim.log";
  const pid_t robot = spawn({own_executable(), "ros-sim", o.ros_scenario, "--quiet", "--latency", latency_file}, log);
  if (robot <= 0) {
    s.notes.push_back("ros reflex: could not start picopilot ros-sim");
    return;
  }

  safety::SafetyParams params = parameters.safety;
  params.watched_threads.clear();
  rt::TaskSpec spec = parameters.tasks.safety;
  spec.period = rt::kNanosPerSecond;  // practically event-driven: each command answers one scan
  rt::RtPolicy policy;
  policy.realtime = o.realtime;
  std::vector<std::string> warnings;
  policy.warn = [&](const std::string& w) { warnings.push_back(w); };
  const double seconds = std::max(2.0, static_cast<double>(o.samples) / 30.0);
  bool degraded = false;
  {
    ros_link::RosBase base(bus, *o.ros, parameters.tasks.ros_link);
    nodes::SafetyNode node(bus, spec, params);
    nodes::bind_base(base, node);
    rt::RealtimeExecutor executor(policy);
    executor.add(node);
    executor.add(base.link_task());
    std::thread runner([&] { executor.run(); });
    const auto start = std::chrono::steady_clock::now();
    auto shown = start;
    while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds + 1.0)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (progress && std::chrono::steady_clock::now() - shown >= std::chrono::seconds(2)) {
        shown = std::chrono::steady_clock::now();
        progress("e2e ros reflex: " + std::to_string(base.counters().scans) + " scans over ROS");
      }
    }
    ::kill(robot, SIGINT);  // ros-sim writes its latencies as it stops
    executor.request_stop();
    runner.join();
    degraded = executor.degraded();
    s.info["ros_reflex"] = {{"robot", o.ros->name},
                            {"scenario", o.ros_scenario},
                            {"master", ros_link::master_uri()},
                            {"scans_received", base.counters().scans},
                            {"twists_sent", base.counters().twists},
                            {"scheduling", sched_text(o.realtime, !degraded, spec.priority)}};
  }
  int status = 0;
  for (int i = 0; i < 100 && ::waitpid(robot, &status, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (::waitpid(robot, &status, WNOHANG) == 0) {
    ::kill(robot, SIGKILL);
    ::waitpid(robot, &status, 0);
  }
  std::vector<double> latency;
  std::ifstream in(latency_file);
  for (double us = 0; in >> us;) latency.push_back(us);
  if (latency.empty()) {
    s.notes.push_back("ros reflex: ros-sim measured nothing (its log: " + log + ")");
    return;
  }
  s.series.push_back(
      make_series("ros_reflex", "over ROS: /pico/laser published -> SafetyNode -> /pico/cmd_vel", std::move(latency)));
  for (const std::string& w : warnings) s.notes.push_back("ros reflex executor: " + w);
  std::filesystem::remove_all(dir);
}

}  // namespace pp::bench
