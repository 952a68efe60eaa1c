// Unknown obstacles: scan clusters the map does not explain, tracked over time (map frame).
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

struct Obstacle {
  uint32_t id = 0;
  double x = 0.0;
  double y = 0.0;
  double length = 0.0;  // extent along x (m)
  double width = 0.0;   // extent along y (m)
  double vx = 0.0;      // estimated velocity (m/s)
  double vy = 0.0;
  double distance = 0.0;  // from the robot centre when measured (m)
  bool dynamic = false;
};

struct Obstacles {
  static constexpr uint32_t kMaxObstacles = 64;
  Header header;
  uint32_t count = 0;
  Obstacle items[kMaxObstacles] = {};
};

}  // namespace pp::msgs
