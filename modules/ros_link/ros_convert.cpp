// The checks and copies between ROS messages and bus messages.
#include "ros_link/ros_convert.hpp"

#include <cmath>
#include <limits>

#include "core/geometry.hpp"

namespace pp::ros_link {

const char* to_string(Refusal r) noexcept {
  switch (r) {
    case Refusal::none:
      return "none";
    case Refusal::too_many_beams:
      return "too many beams";
    case Refusal::too_few_beams:
      return "too few beams";
    case Refusal::bad_geometry:
      return "bad scan geometry";
    case Refusal::nan_ranges:
      return "NaN ranges";
    case Refusal::non_finite_pose:
      return "non-finite pose";
    case Refusal::non_finite_twist:
      return "non-finite twist";
    case Refusal::stale_stamp:
      return "stamp in the past";
    case Refusal::future_stamp:
      return "stamp in the future";
  }
  return "?";
}

Refusal to_bus_scan(const sensor_msgs::LaserScan& in, const RobotProfile& profile, msgs::LaserScan& out) noexcept {
  const std::size_t n = in.ranges.size();
  if (n > msgs::LaserScan::kMaxBeams) return Refusal::too_many_beams;
  if (n < static_cast<std::size_t>(profile.laser_min_beams)) return Refusal::too_few_beams;
  const double sweep = static_cast<double>(in.angle_increment) * static_cast<double>(n - 1);
  if (!std::isfinite(in.angle_min) || !std::isfinite(in.angle_increment) || in.angle_increment <= 0.0f ||
      !std::isfinite(in.range_min) || !std::isfinite(in.range_max) || in.range_min < 0.0f ||
      in.range_max <= in.range_min || sweep > 2.0 * kPi + 1e-3 || std::fabs(in.angle_min) > 2.0 * kPi) {
    return Refusal::bad_geometry;
  }
  std::size_t nan_beams = 0;
  for (float r : in.ranges) nan_beams += std::isnan(r) ? 1 : 0;
  if (static_cast<double>(nan_beams) > profile.laser_max_nan_fraction * static_cast<double>(n))
    return Refusal::nan_ranges;
  out.angle_min = in.angle_min;
  out.angle_increment = in.angle_increment;
  out.range_min = in.range_min;
  out.range_max = in.range_max;
  out.count = static_cast<uint32_t>(n);
  for (std::size_t i = 0; i < n; ++i) out.ranges[i] = in.ranges[i];
  return Refusal::none;
}

double yaw_of(const geometry_msgs::Quaternion& q) noexcept {
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!std::isfinite(norm) || norm < 1e-9) return std::numeric_limits<double>::quiet_NaN();
  const double x = q.x / norm, y = q.y / norm, z = q.z / norm, w = q.w / norm;
  // Yaw of the rotation (z-y-x convention): a slightly tilted base still yields its heading.
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

geometry_msgs::Quaternion quaternion_of(double yaw) noexcept {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

Refusal to_bus_odometry(const nav_msgs::Odometry& in, msgs::Odometry& out) noexcept {
  const auto& p = in.pose.pose.position;
  const double yaw = yaw_of(in.pose.pose.orientation);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(yaw))
    return Refusal::non_finite_pose;
  const auto& t = in.twist.twist;
  if (!std::isfinite(t.linear.x) || !std::isfinite(t.linear.y) || !std::isfinite(t.angular.z))
    return Refusal::non_finite_twist;
  out.x = p.x;
  out.y = p.y;
  out.theta = wrap_angle(yaw);
  out.vx = t.linear.x;
  out.vy = t.linear.y;
  out.w = t.angular.z;
  return Refusal::none;
}

geometry_msgs::Twist to_twist(const msgs::BaseCommand& c) noexcept {
  geometry_msgs::Twist t;
  if (std::isfinite(c.vx) && std::isfinite(c.vy) && std::isfinite(c.w)) {
    t.linear.x = c.vx;
    t.linear.y = c.vy;
    t.angular.z = c.w;
  }
  return t;
}

void to_ros_scan(const msgs::LaserScan& in, sensor_msgs::LaserScan& out) {
  out.angle_min = static_cast<float>(in.angle_min);
  out.angle_increment = static_cast<float>(in.angle_increment);
  out.angle_max = static_cast<float>(in.angle_min + in.angle_increment * (in.count > 0 ? in.count - 1 : 0));
  out.range_min = in.range_min;
  out.range_max = in.range_max;
  out.time_increment = 0.0f;
  out.scan_time = 0.0f;
  out.ranges.assign(in.ranges, in.ranges + in.count);
  out.intensities.clear();
}

void to_ros_odometry(const msgs::Odometry& in, nav_msgs::Odometry& out) {
  out.pose.pose.position.x = in.x;
  out.pose.pose.position.y = in.y;
  out.pose.pose.position.z = 0.0;
  out.pose.pose.orientation = quaternion_of(in.theta);
  out.twist.twist.linear.x = in.vx;
  out.twist.twist.linear.y = in.vy;
  out.twist.twist.angular.z = in.w;
}

int64_t to_nanos(const ros::Time& t) noexcept {
  return static_cast<int64_t>(t.sec) * 1'000'000'000 + static_cast<int64_t>(t.nsec);
}

ros::Time to_ros_time(int64_t ns) noexcept {
  if (ns <= 0) return ros::Time(0, 0);
  ros::Time t;
  t.sec = static_cast<uint32_t>(ns / 1'000'000'000);
  t.nsec = static_cast<uint32_t>(ns % 1'000'000'000);
  return t;
}

}  // namespace pp::ros_link
