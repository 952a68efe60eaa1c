// A robot-frame velocity request (vx, vy forward/left, w counter-clockwise) and its limits.
#pragma once

#include <algorithm>
#include <cmath>

namespace pp::mission {

struct Twist {
  double vx = 0.0;
  double vy = 0.0;
  double w = 0.0;
};

// Clips the translational speed's magnitude (not each component) and the turn rate.
inline Twist clip(Twist t, double max_speed, double max_turn) noexcept {
  const double v = std::hypot(t.vx, t.vy);
  if (v > max_speed && v > 0.0) {
    t.vx *= max_speed / v;
    t.vy *= max_speed / v;
  }
  t.w = std::clamp(t.w, -max_turn, max_turn);
  return t;
}

}  // namespace pp::mission
