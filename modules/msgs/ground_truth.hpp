// The simulator's true robot pose (map frame) and twist: for the referee and the pictures only.
// No controller module may subscribe to it.
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

struct GroundTruth {
  Header header;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double vx = 0.0;  // robot frame
  double vy = 0.0;
  double w = 0.0;
};

}  // namespace pp::msgs
