// Reads the "robot" section; the upper bounds of the speeds are the robot's fixed facts.
#include "config/robot_limits.hpp"

#include "core/robot.hpp"

namespace pp::config {

void read_section(Node& n, RobotLimits& limits) {
  n.number("max_speed", limits.max_speed, 0.0, robot::kMaxSpeed);
  n.number("max_turn_rate", limits.max_turn_rate, 0.0, robot::kMaxTurnRate);
  n.number("max_accel", limits.max_accel, 0.05, 10.0);
  n.number("max_angular_accel", limits.max_angular_accel, 0.05, 20.0);
}

}  // namespace pp::config
