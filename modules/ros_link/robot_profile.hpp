// A robot as ROS 1 shows it: topic and frame names, footprint and limits, and how much the link to
// it may be trusted (sensor timeouts, stamp tolerances, laser sanity). One file per robot in
// config/robots/ (pico.yaml is the shipped default); nothing robot-specific about ROS is in code.
#pragma once

#include <string>

#include "config/config.hpp"
#include "core/result.hpp"

namespace pp::ros_link {

struct RobotTopics {
  std::string laser = "/pico/laser";          // sensor_msgs/LaserScan, robot -> controller
  std::string odom = "/pico/odom";            // nav_msgs/Odometry, robot -> controller
  std::string cmd_vel = "/pico/cmd_vel";      // geometry_msgs/Twist, controller -> robot
  std::string open_door = "/pico/open_door";  // std_msgs/Empty, the door bell
  std::string speak = "/pico/speak";          // std_msgs/String, text to speech
};

struct RobotFrames {
  std::string map = "map";
  std::string odom = "odomframe";
  std::string base = "base_link";
  std::string laser = "/pico/laser";
};

struct RobotProfile {
  std::string name = "pico";
  RobotTopics topics;
  RobotFrames frames;
  // Footprint rectangle (robot frame, m). Must equal the compiled one (core/robot.hpp): the
  // planners and the safety monitor are built around it; checked at start-up.
  double footprint_x_min = -0.10, footprint_x_max = 0.10;
  double footprint_y_min = -0.20, footprint_y_max = 0.20;
  double max_speed = 0.5;      // m/s the robot accepts; the safety monitor never goes above it
  double max_turn_rate = 1.2;  // rad/s
  // Laser sanity: fewer beams or more NaN beams than this and a scan is refused whole.
  int laser_min_beams = 100;
  double laser_max_nan_fraction = 0.01;
  // The link: no laser or no odometry for this long and the robot counts as lost.
  double sensor_timeout_s = 0.25;
  double master_check_period_s = 0.5;  // how often the ROS master is asked whether it is there
  // Stamps (the robot's wall clock) against the fastest delivery seen: older than max_lag or newer
  // than max_lead is refused; a shift that lasts reanchor_s is taken as the robot's clock jumping.
  double stamp_max_lag_s = 0.5;
  double stamp_max_lead_s = 0.5;
  double stamp_reanchor_s = 2.0;
  // Without a base command from the safety monitor for this long, a zero Twist is sent.
  double command_timeout_s = 0.1;
  // For the people watching (rviz, rosbag): picopilot's own topics live under this prefix.
  std::string watch_prefix = "/picopilot";
  double watch_rate_hz = 10.0;
};

void read_section(config::Node& n, RobotTopics& topics);
void read_section(config::Node& n, RobotFrames& frames);
void read_section(config::Node& n, RobotProfile& profile);

// Reads config/robots/NAME.yaml (every key required; errors name file, line, key and range) and
// checks the footprint against the compiled one.
Result<RobotProfile> load_robot_profile(const std::string& path);

}  // namespace pp::ros_link
