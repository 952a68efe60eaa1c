// The ROS <-> bus message checks: what is refused, and that what is accepted is copied exactly.
#include "ros_link/ros_convert.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/geometry.hpp"

namespace pp::ros_link {
namespace {

sensor_msgs::LaserScan pico_scan() {
  sensor_msgs::LaserScan s;
  s.angle_min = -2.0f;
  s.angle_increment = 4.0f / 999.0f;
  s.angle_max = 2.0f;
  s.range_min = 0.01f;
  s.range_max = 10.0f;
  s.ranges.assign(1000, 3.0f);
  return s;
}

nav_msgs::Odometry odometry(double x, double y, double yaw) {
  nav_msgs::Odometry o;
  o.pose.pose.position.x = x;
  o.pose.pose.position.y = y;
  o.pose.pose.orientation = quaternion_of(yaw);
  o.twist.twist.linear.x = 0.2;
  o.twist.twist.linear.y = -0.1;
  o.twist.twist.angular.z = 0.5;
  return o;
}

}  // namespace

TEST_CASE("a PICO scan is copied beam for beam, no-return values included") {
  const RobotProfile profile;
  sensor_msgs::LaserScan in = pico_scan();
  in.ranges[0] = 0.0f;                                     // the course's "no return"
  in.ranges[1] = std::numeric_limits<float>::infinity();   // REP 117 "no return"
  in.ranges[2] = std::numeric_limits<float>::quiet_NaN();  // one NaN is within the profile's 1 %
  in.ranges[999] = 1.25f;
  msgs::LaserScan out{};
  REQUIRE(to_bus_scan(in, profile, out) == Refusal::none);
  CHECK(out.count == 1000);
  CHECK(out.angle_min == Approx(-2.0));
  CHECK(out.angle_increment == Approx(4.0 / 999.0));
  CHECK(out.range_min == 0.01f);
  CHECK(out.range_max == 10.0f);
  CHECK(out.ranges[0] == 0.0f);
  CHECK(std::isinf(out.ranges[1]));
  CHECK(std::isnan(out.ranges[2]));
  CHECK(out.ranges[999] == 1.25f);
}

TEST_CASE("scans that do not fit the bus message or the profile are refused whole") {
  const RobotProfile profile;
  msgs::LaserScan out{};
  out.count = 7;  // must stay untouched by a refusal
  sensor_msgs::LaserScan s = pico_scan();
  s.ranges.assign(msgs::LaserScan::kMaxBeams + 1, 3.0f);
  CHECK(to_bus_scan(s, profile, out) == Refusal::too_many_beams);
  s = pico_scan();
  s.ranges.assign(10, 3.0f);
  CHECK(to_bus_scan(s, profile, out) == Refusal::too_few_beams);
  s = pico_scan();
  s.angle_increment = 0.0f;
  CHECK(to_bus_scan(s, profile, out) == Refusal::bad_geometry);
  s = pico_scan();
  s.angle_min = std::numeric_limits<float>::quiet_NaN();
  CHECK(to_bus_scan(s, profile, out) == Refusal::bad_geometry);
  s = pico_scan();
  s.range_max = 0.0f;
  CHECK(to_bus_scan(s, profile, out) == Refusal::bad_geometry);
  s = pico_scan();
  s.angle_increment = 0.01f;  // 1000 beams over 10 rad: more than a turn
  CHECK(to_bus_scan(s, profile, out) == Refusal::bad_geometry);
  s = pico_scan();
  for (std::size_t i = 0; i < 11; ++i) s.ranges[i * 90] = std::numeric_limits<float>::quiet_NaN();
  CHECK(to_bus_scan(s, profile, out) == Refusal::nan_ranges);  // 11 of 1000 > 1 %
  CHECK(out.count == 7);
}

TEST_CASE("odometry: the yaw of the quaternion, the twist in the robot frame; a NaN pose is refused") {
  msgs::Odometry out{};
  nav_msgs::Odometry in = odometry(1.5, -2.0, 2.5);
  for (double& c : in.pose.covariance) c = std::numeric_limits<double>::quiet_NaN();  // not used
  REQUIRE(to_bus_odometry(in, out) == Refusal::none);
  CHECK(out.x == 1.5);
  CHECK(out.y == -2.0);
  CHECK(out.theta == Approx(2.5));
  CHECK(out.vx == 0.2);
  CHECK(out.vy == -0.1);
  CHECK(out.w == 0.5);

  in.pose.pose.orientation.x = 0.0;  // an unnormalised quaternion still has its yaw
  in.pose.pose.orientation.z *= 3.0;
  in.pose.pose.orientation.w *= 3.0;
  REQUIRE(to_bus_odometry(in, out) == Refusal::none);
  CHECK(out.theta == Approx(2.5));

  in = odometry(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  CHECK(to_bus_odometry(in, out) == Refusal::non_finite_pose);
  in = odometry(0.0, 0.0, 0.0);
  in.pose.pose.orientation = geometry_msgs::Quaternion{};  // all zero
  in.pose.pose.orientation.w = 0.0;
  CHECK(to_bus_odometry(in, out) == Refusal::non_finite_pose);
  in = odometry(0.0, 0.0, 0.0);
  in.twist.twist.angular.z = std::numeric_limits<double>::infinity();
  CHECK(to_bus_odometry(in, out) == Refusal::non_finite_twist);
}

TEST_CASE("the base reference: the safety monitor's command, zero when it is not finite") {
  msgs::BaseCommand c;
  c.vx = 0.3;
  c.vy = -0.2;
  c.w = 1.1;
  geometry_msgs::Twist t = to_twist(c);
  CHECK(t.linear.x == 0.3);
  CHECK(t.linear.y == -0.2);
  CHECK(t.angular.z == 1.1);
  CHECK(t.linear.z == 0.0);
  c.w = std::numeric_limits<double>::quiet_NaN();
  t = to_twist(c);
  CHECK(t.linear.x == 0.0);
  CHECK(t.angular.z == 0.0);
}

TEST_CASE("bus -> ROS for the stand-in robot, and back, is the identity") {
  msgs::LaserScan scan{};
  scan.angle_min = -2.0;
  scan.angle_increment = 4.0 / 999.0;
  scan.range_min = 0.01f;
  scan.range_max = 10.0f;
  scan.count = 1000;
  for (uint32_t i = 0; i < scan.count; ++i) scan.ranges[i] = 0.5f + 0.001f * static_cast<float>(i);
  sensor_msgs::LaserScan ros_scan;
  to_ros_scan(scan, ros_scan);
  CHECK(ros_scan.angle_max == Approx(2.0));
  msgs::LaserScan back{};
  REQUIRE(to_bus_scan(ros_scan, RobotProfile{}, back) == Refusal::none);
  CHECK(back.count == scan.count);
  CHECK(back.ranges[777] == scan.ranges[777]);

  msgs::Odometry odom{};
  odom.x = 3.0;
  odom.y = 4.0;
  odom.theta = -3.0;
  nav_msgs::Odometry ros_odom;
  to_ros_odometry(odom, ros_odom);
  msgs::Odometry odom_back{};
  REQUIRE(to_bus_odometry(ros_odom, odom_back) == Refusal::none);
  CHECK(odom_back.theta == Approx(-3.0));
  CHECK(yaw_of(quaternion_of(kPi)) == Approx(kPi));
}

TEST_CASE("ROS time and nanoseconds") {
  CHECK(to_nanos(ros::Time(12, 345)) == 12'000'000'345);
  CHECK(to_ros_time(12'000'000'345) == ros::Time(12, 345));
  CHECK(to_ros_time(-5) == ros::Time(0, 0));
}

}  // namespace pp::ros_link
