// End to end: from a scan's publication to the gated BaseCommand on base/cmd, measured from
// outside the nodes by an observer thread (SCHED_FIFO above every node) that records when each
// message arrives.
// - reflex: the SafetyNode alone on the bus, woken by the scan (its periodic cycle disabled so
//   every command answers one scan): scan published -> safety cycle starts -> gated command.
// - in process: the safety monitor's on_scan + step without the bus (the safety cycle bench).
// - pipeline: the whole system in real time on a scenario (simulator, sensing, localization,
//   obstacles, planning, control, mission, safety): scan published (as the observer saw it on
//   base/scan) -> sensing/scan, pose and obstacles of that scan -> the first control request
//   after all three -> its gated command; every stage is woken by its input (control by the pose
//   and the obstacles, its period only a fallback). Beside the latencies, each stage's work: the
//   execution time of its cycles that began with input waiting (sensing, localization, obstacles,
//   control, safety).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "bench/section.hpp"
#include "map/map.hpp"
#include "ros_link/robot_profile.hpp"
#include "rt/bus.hpp"
#include "scenario/scenario.hpp"
#include "system/system.hpp"

namespace pp::bench {

struct E2eOptions {
  std::size_t samples = 600;  // reflex: scans at 100 Hz; pipeline: scans at 30 Hz (samples / 30 s)
  bool realtime = true;
  int observer_priority = 95;
  bool reflex = true;
  bool pipeline = true;
  // --base ros: also the reflex over ROS against a stand-in robot (`picopilot ros-sim` started
  // from this executable on the room of ros_scenario): /pico/laser published -> ROS base ->
  // SafetyNode -> the Twist on /pico/cmd_vel received by the robot. Needs a ROS master.
  std::optional<ros_link::RobotProfile> ros;
  std::string ros_scenario;
};

// - over ROS (with options.ros): the same reflex with the robot in another process, timed by the
//   robot itself: its scan's publication -> the first base reference it received after it.
// scenario, map and parameters: the pipeline's run (e.g. maps/scenarios/hospital_demo.yaml with
// the configuration's parameters); the reflex uses parameters.safety and parameters.tasks.safety.
Section run_e2e(rt::Bus& bus, const scenario::Scenario& scenario, const map::Map& map,
                const system::Parameters& parameters, const E2eOptions& options, const Progress& progress);

}  // namespace pp::bench
