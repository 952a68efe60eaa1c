// Section "robot": the motion limits the controller plans with. They may be tighter than the
// hardware and rules (core/robot.hpp), never looser.
#pragma once

#include "config/config.hpp"

namespace pp::config {

struct RobotLimits {
  double max_speed = 0.497;        // m/s, magnitude of (vx, vy): PICO's 0.5 less odometry noise
  double max_turn_rate = 1.193;    // rad/s: 1.2 with the same margin
  double max_accel = 1.0;          // m/s^2
  double max_angular_accel = 3.0;  // rad/s^2
};

void read_section(Node& n, RobotLimits& limits);

}  // namespace pp::config
