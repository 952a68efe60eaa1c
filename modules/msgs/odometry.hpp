// Wheel odometry: pose in the odometry frame (starts at 0,0,0 where the robot started) and the
// measured twist in the robot frame.
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

struct Odometry {
  Header header;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // (-pi, pi]
  double vx = 0.0;
  double vy = 0.0;
  double w = 0.0;
};

}  // namespace pp::msgs
