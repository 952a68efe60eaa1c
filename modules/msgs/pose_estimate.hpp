// The localization's belief of the robot pose in the map frame.
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

struct PoseEstimate {
  Header header;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double covariance[9] = {};  // row-major 3x3 over (x, y, theta)
  bool converged = false;     // judged from particle spread and scan-to-map agreement
};

}  // namespace pp::msgs
