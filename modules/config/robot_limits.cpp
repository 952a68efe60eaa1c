// Reads the "robot" section; the upper bounds of the speeds are the robot's fixed facts.
#include "config/robot_limits.hpp"

#include "core/robot.hpp"

namespace pp::config {

void read_section(Node& n, RobotLimits& limits) {
  limits.max_speed = n.number("max_speed", 0.0, robot::kMaxSpeed);
  limits.max_turn_rate = n.number("max_turn_rate", 0.0, robot::kMaxTurnRate);
  limits.max_accel = n.number("max_accel", 0.05, 10.0);
  limits.max_angular_accel = n.number("max_angular_accel", 0.05, 20.0);
}

}  // namespace pp::config
