// What the mission asks navigation to reach (map frame). A new id means a new goal.
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

struct NavGoal {
  Header header;
  uint64_t id = 0;
  bool active = false;  // false: stop and hold
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double tolerance_xy = 0.05;     // m
  double tolerance_theta = 0.05;  // rad
};

}  // namespace pp::msgs
