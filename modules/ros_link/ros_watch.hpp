// What the people watching from a laptop see (rviz, rostopic, rosbag record), published from the
// bus at the profile's watch rate on a thread of its own: the pose estimate
// (geometry_msgs/PoseWithCovarianceStamped), the global path (nav_msgs/Path), the known map
// (nav_msgs/OccupancyGrid, latched), the safety monitor's state (std_msgs/String), and tf
// map -> odom -> base_link -> laser, and the scans picopilot accepted (sensor_msgs/LaserScan, in
// the laser frame without a leading '/', which tf2 and so rviz refuse; the course's robot sends
// /pico/laser). Topic names: the profile's watch prefix + /pose, /path, /map, /safety, /scan.
#pragma once

#include <memory>
#include <optional>

#include "map/map.hpp"
#include "ros_link/robot_profile.hpp"
#include "rt/bus.hpp"

namespace pp::ros_link {

class RosWatch {
 public:
  // Needs start_ros() first. `map`: the known map (none for the escape room).
  RosWatch(rt::Bus& bus, const RobotProfile& profile, const map::Map* map);
  ~RosWatch();
  RosWatch(const RosWatch&) = delete;
  RosWatch& operator=(const RosWatch&) = delete;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace pp::ros_link
