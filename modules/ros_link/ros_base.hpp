// The robot over ROS 1 as the base on the bus: the robot's laser and odometry become base/scan and
// base/odom, and the safety monitor's base/cmd (never the controller's request) becomes the
// robot's base reference. Mission announcements go to the robot's speech topic, door requests to
// its door bell. roscpp runs on threads of its own; no real-time task ever waits on ROS: the only
// real-time part is the link task, which judges from atomics whether the robot is still there.
//
// Losing the robot (no laser or odometry for the profile's sensor_timeout, or the ROS master gone)
// is a fault: the link task reports it, the safety monitor stops on the stale input, and the
// sender sends a zero reference while the connection allows. When the robot comes back,
// everything goes on without a restart.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "ros_link/robot_profile.hpp"
#include "ros_link/ros_convert.hpp"
#include "rt/bus.hpp"
#include "rt/latest_value.hpp"
#include "rt/task.hpp"

namespace pp::ros_link {

enum class LinkState : uint8_t { waiting, ok, no_laser, no_odometry, no_master };
const char* to_string(LinkState s) noexcept;

struct LinkCounters {
  uint64_t scans = 0;  // accepted and published on base/scan
  uint64_t odometry = 0;
  uint64_t unstamped = 0;                         // stamp 0: receipt time used
  uint64_t reanchored = 0;                        // the robot's clock jumped and the offset followed
  uint64_t twists = 0;                            // base references sent
  uint64_t zero_twists = 0;                       // of those, zeros sent by the link itself (no command, no master)
  uint64_t lost = 0;                              // times the robot went away
  std::array<uint64_t, kRefusalKinds> refused{};  // by Refusal
};

class RosBase {
 public:
  // Needs start_ros() first. Subscribes and advertises the profile's topics.
  RosBase(rt::Bus& bus, const RobotProfile& profile, rt::TaskSpec link_spec);
  ~RosBase();  // sends a zero reference, stops its threads
  RosBase(const RosBase&) = delete;
  RosBase& operator=(const RosBase&) = delete;

  rt::Task& link_task();
  // As nodes::SimNode: the base's own publishers, and the only command it obeys, which the
  // safety monitor writes in-process (SafetyNode::command_to): nothing else is ever sent to the
  // robot as a reference. Until then the robot gets zero references.
  rt::Origin scan_origin() const noexcept;
  rt::Origin odometry_origin() const noexcept;
  rt::LatestValue<msgs::BaseCommand>& command_input() noexcept;
  LinkState state() const noexcept;
  // What went on: "laser 3012, odometry 3012, refused 2 (NaN ranges 1, stamp in the past 1) ...".
  LinkCounters counters() const noexcept;
  std::string summary() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace pp::ros_link
