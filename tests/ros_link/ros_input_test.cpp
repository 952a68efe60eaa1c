// Bad ROS input, sent by a small ROS publisher in this process to picopilot's ROS base: each kind
// is refused and counted and never reaches the bus, good messages around it still do, and when
// only bad scans come the safety monitor stops the robot (a zero Twist on /pico/cmd_vel).
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>

#include "../support/ros_master.hpp"
#include "msgs/topics.hpp"
#include "nodes/safety_node.hpp"
#include "ros_link/ros_base.hpp"
#include "ros_link/ros_session.hpp"
#include "rt/bus.hpp"

namespace pp {
namespace {

using ros_link::Refusal;
using Clock = std::chrono::steady_clock;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A room 3 m around, with laser noise: the safety monitor refuses a scan repeated bit for bit.
sensor_msgs::LaserScan scan_at(const ros::Time& stamp) {
  static unsigned noise = 1;
  sensor_msgs::LaserScan s;
  s.header.stamp = stamp;
  s.header.frame_id = "/pico/laser";
  s.angle_min = -2.0f;
  s.angle_increment = 4.0f / 999.0f;
  s.angle_max = 2.0f;
  s.range_min = 0.01f;
  s.range_max = 10.0f;
  s.ranges.resize(1000);
  for (float& r : s.ranges) {
    noise = noise * 1103515245u + 12345u;
    r = 3.0f + 0.01f * static_cast<float>((noise >> 16) % 100) / 100.0f;
  }
  return s;
}

nav_msgs::Odometry odom_at(const ros::Time& stamp) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = "odomframe";
  o.pose.pose.orientation.w = 1.0;
  return o;
}

uint64_t refused(const ros_link::RosBase& base, Refusal r) { return base.counters().refused[static_cast<int>(r)]; }

}  // namespace

TEST_CASE("bad ROS input is refused and counted, and the base stops where it must") {
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/picopilot_ros_input_" + std::to_string(::getpid());
  test::RosMaster master(dir);
  REQUIRE(master.up());
  REQUIRE(ros_link::start_ros("picopilot_input_test", 10.0));
  auto bus = rt::Bus::start(rt::BusMode::embedded, "picopilot-ros-input-test");
  REQUIRE(bus);
  {
    const ros_link::RobotProfile profile;  // PICO's
    ros_link::RosBase base(**bus, profile, rt::TaskSpec{"ros_link", rt::from_millis(20), rt::from_millis(10), 1});
    safety::SafetyParams params;
    params.watched_threads.clear();
    nodes::SafetyNode safety(**bus, rt::TaskSpec{"safety", rt::from_millis(10), rt::from_millis(5), 1}, params);
    nodes::bind_base(base, safety);
    rt::Subscriber<msgs::LaserScan> bus_scans(**bus, topics::kBaseScan, rt::QueueKind::queued, 64);
    rt::Subscriber<msgs::Odometry> bus_odoms(**bus, topics::kBaseOdom, rt::QueueKind::queued, 64);
    rt::Publisher<msgs::BaseCommand> request(**bus, topics::kCommandRequest);

    ros::NodeHandle nh;
    ros::Publisher laser = nh.advertise<sensor_msgs::LaserScan>(profile.topics.laser, 16);
    ros::Publisher odom = nh.advertise<nav_msgs::Odometry>(profile.topics.odom, 16);
    geometry_msgs::Twist last_twist;
    uint64_t twists = 0;
    ros::Subscriber cmd =
        nh.subscribe<geometry_msgs::Twist>(profile.topics.cmd_vel, 64, [&](const geometry_msgs::Twist::ConstPtr& t) {
          last_twist = *t;
          ++twists;
        });
    for (int i = 0;
         i < 300 && (laser.getNumSubscribers() == 0 || odom.getNumSubscribers() == 0 || cmd.getNumPublishers() == 0);
         ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    REQUIRE(laser.getNumSubscribers() > 0);
    REQUIRE(cmd.getNumPublishers() > 0);

    // Runs the robot's side for `seconds`: good odometry, the given scan, a request to drive,
    // the safety monitor and the link task, at their rates.
    const auto drive = [&](double seconds, const std::function<sensor_msgs::LaserScan()>& make_scan) {
      const auto until = Clock::now() + std::chrono::duration<double>(seconds);
      for (int tick = 0; Clock::now() < until; ++tick) {
        if (tick % 3 == 0) {
          laser.publish(make_scan());
          odom.publish(odom_at(ros::Time::now()));
        }
        msgs::BaseCommand r;
        r.header.stamp_ns = rt::monotonic_now();
        r.vx = 0.2;
        r.source = msgs::CommandSource::teleop;
        request.publish(r);
        const rt::Nanos now = rt::monotonic_now();
        safety.step(now);
        base.link_task().step(now);
        ros::spinOnce();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    };
    const auto good = [] { return scan_at(ros::Time::now()); };

    drive(1.5, good);
    INFO("safety: " << msgs::to_string(safety.last_status().state) << " "
                    << msgs::to_string(safety.last_status().reason) << " faults "
                    << safety.last_status().active_faults);
    CHECK(base.state() == ros_link::LinkState::ok);
    CHECK(last_twist.linear.x > 0.1);  // the safety monitor lets the request through
    const uint64_t good_scans = base.counters().scans;
    CHECK(good_scans >= 30);
    bus_scans.drain([](const msgs::LaserScan&) {});
    bus_odoms.drain([](const msgs::Odometry&) {});

    // One of each kind, between good messages.
    const auto send_and_settle = [&](auto&& send) {
      send();
      drive(0.1, good);
    };
    send_and_settle([&] {
      sensor_msgs::LaserScan s = good();
      s.ranges.assign(msgs::LaserScan::kMaxBeams + 200, 3.0f);
      laser.publish(s);
    });
    send_and_settle([&] {
      sensor_msgs::LaserScan s = good();
      for (float& r : s.ranges) r = std::numeric_limits<float>::quiet_NaN();
      laser.publish(s);
    });
    send_and_settle([&] { laser.publish(scan_at(ros::Time::now() - ros::Duration(10.0))); });
    send_and_settle([&] { laser.publish(scan_at(ros::Time::now() + ros::Duration(10.0))); });
    send_and_settle([&] {
      nav_msgs::Odometry o = odom_at(ros::Time::now());
      o.pose.pose.position.x = kNaN;
      odom.publish(o);
    });
    send_and_settle([&] { odom.publish(odom_at(ros::Time::now() - ros::Duration(10.0))); });
    uint64_t fine_covariance_before = base.counters().odometry;
    send_and_settle([&] {
      nav_msgs::Odometry o = odom_at(ros::Time::now());
      for (double& c : o.pose.covariance) c = kNaN;  // picopilot does not use it: fine
      // Marked by its velocity: a marker in the pose would be an odometry jump, which the safety
      // monitor rightly stops for whenever ROS delivers it apart from the next good message.
      o.twist.twist.linear.x = 0.123;
      odom.publish(o);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));

    CHECK(refused(base, Refusal::too_many_beams) == 1);
    CHECK(refused(base, Refusal::nan_ranges) == 1);
    CHECK(refused(base, Refusal::stale_stamp) == 2);  // the scan and the odometry
    CHECK(refused(base, Refusal::future_stamp) == 1);
    CHECK(refused(base, Refusal::non_finite_pose) == 1);
    CHECK(base.counters().odometry > fine_covariance_before);
    // Nothing refused reached the bus; everything else did.
    bool odd_scan = false, odd_odom = false, covariance_one = false;
    const std::size_t scans_on_bus = bus_scans.drain(
        [&](const msgs::LaserScan& s) { odd_scan = odd_scan || s.count != 1000 || std::isnan(s.ranges[0]); });
    bus_odoms.drain([&](const msgs::Odometry& o) {
      odd_odom = odd_odom || std::isnan(o.x);
      covariance_one = covariance_one || o.vx == 0.123;
    });
    CHECK(scans_on_bus == base.counters().scans - good_scans);
    CHECK_FALSE(odd_scan);
    CHECK_FALSE(odd_odom);
    CHECK(covariance_one);
    CHECK(base.state() == ros_link::LinkState::ok);
    CHECK(last_twist.linear.x > 0.1);  // a few bad messages between good ones change nothing

    // Only NaN scans from now on: no scan reaches the safety monitor, which stops the robot; the
    // link reports the laser lost.
    const uint64_t nan_before = refused(base, Refusal::nan_ranges);
    drive(1.0, [] {
      sensor_msgs::LaserScan s = scan_at(ros::Time::now());
      for (float& r : s.ranges) r = std::numeric_limits<float>::quiet_NaN();
      return s;
    });
    CHECK(refused(base, Refusal::nan_ranges) >= nan_before + 25);
    CHECK(base.state() == ros_link::LinkState::no_laser);
    CHECK(twists > 100);
    CHECK(last_twist.linear.x == 0.0);
    CHECK(last_twist.linear.y == 0.0);
    CHECK(last_twist.angular.z == 0.0);

    // The laser comes back: the robot moves again.
    drive(2.0, good);
    CHECK(base.state() == ros_link::LinkState::ok);
    CHECK(last_twist.linear.x > 0.1);
  }
}

}  // namespace pp
