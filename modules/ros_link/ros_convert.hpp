// Between ROS 1 messages and picopilot's bus messages, with no ROS runtime and no threads, so the
// mapping and its refusals can be tested on their own. A ROS message that does not fit the bus
// message or the robot profile is refused whole (never half-used), with the reason as a value.
#pragma once

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>

#include <cstdint>

#include "msgs/base_command.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/odometry.hpp"
#include "ros_link/robot_profile.hpp"

namespace pp::ros_link {

enum class Refusal : uint8_t {
  none,
  too_many_beams,   // more than msgs::LaserScan::kMaxBeams
  too_few_beams,    // fewer than the profile's laser.min_beams
  bad_geometry,     // angle_min/increment/range limits not finite, increment <= 0, sweep > 2 pi
  nan_ranges,       // more NaN beams than the profile's laser.max_nan_fraction
  non_finite_pose,  // position or orientation NaN/inf, or a zero quaternion
  non_finite_twist,
  stale_stamp,   // older than the freshest delivery by more than link.stamp_max_lag
  future_stamp,  // newer than the freshest delivery by more than link.stamp_max_lead
};
constexpr int kRefusalKinds = 9;
const char* to_string(Refusal r) noexcept;

// Fills everything but the header. Ranges are copied as sent: below range_min, above range_max,
// +-inf (REP 117 "no return") and the few NaN the profile allows all read as "no return".
Refusal to_bus_scan(const sensor_msgs::LaserScan& in, const RobotProfile& profile, msgs::LaserScan& out) noexcept;
// Pose (x, y, yaw of the quaternion) and the twist in the robot frame; fills all but the header.
// The covariances are not used, so whatever they hold is fine.
Refusal to_bus_odometry(const nav_msgs::Odometry& in, msgs::Odometry& out) noexcept;
// The base reference for the robot; a non-finite component gives a zero Twist.
geometry_msgs::Twist to_twist(const msgs::BaseCommand& command) noexcept;

// The other way, for the stand-in robot (ros-sim) and the watch topics. Allocates.
void to_ros_scan(const msgs::LaserScan& in, sensor_msgs::LaserScan& out);
void to_ros_odometry(const msgs::Odometry& in, nav_msgs::Odometry& out);

double yaw_of(const geometry_msgs::Quaternion& q) noexcept;  // NaN for a non-finite or zero q
geometry_msgs::Quaternion quaternion_of(double yaw) noexcept;

// ROS time <-> nanoseconds; a negative or overflowing value saturates.
int64_t to_nanos(const ros::Time& t) noexcept;
ros::Time to_ros_time(int64_t ns) noexcept;

}  // namespace pp::ros_link
