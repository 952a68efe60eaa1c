// A stand-in PICO on ROS 1: the built-in simulator's world behind exactly the robot's topics
// (the profile's laser, odometry, base reference, door bell and speech), with the course
// simulator's types, rates and laser geometry (1000 beams over -2..2 rad at 30 Hz, odometry at
// 30 Hz, the last reference held until the next), judged by the same referee as every other run.
// Any ROS program written for PICO can drive it; picopilot's tests drive it with --base ros.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "core/result.hpp"
#include "map/map.hpp"
#include "record/recorder.hpp"
#include "referee/report.hpp"
#include "ros_link/robot_profile.hpp"
#include "scenario/scenario.hpp"
#include "sim/world.hpp"

namespace pp::ros_link {

struct RosSimOptions {
  std::optional<record::Options> record;  // pictures of the run
  bool quiet = false;                     // no progress lines
  double progress_period_s = 5.0;
  double settle_s = 3.0;  // keeps running this long after the referee judged the mission done
  // For picopilot-bench e2e --base ros: writes, per scan, the time from its publication to the
  // first base reference that arrived after it (microseconds, one per line) to this file.
  std::string latency_path;
};

class RosSim {
 public:
  // Needs start_ros() first.
  RosSim(const map::Map& map, const scenario::Scenario& scenario, sim::World world, const RobotProfile& profile,
         RosSimOptions options);
  ~RosSim();

  // Runs on the real clock until the mission is done (and settle_s more), the scenario's time
  // limit, or `stop`. The world's clock starts with the first base reference, so a controller's
  // start-up does not count against the time limit or the idle rule; until then the robot stands
  // at its start and its sensors report that.
  referee::Report run(const std::atomic<bool>& stop);
  // Writes the run's PNG (when recording) with `result` as the picture's second title line.
  Result<std::string> write_png(const std::string& path, const std::string& result);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace pp::ros_link
