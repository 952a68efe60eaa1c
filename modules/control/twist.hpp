// A velocity command for the holonomic base (robot frame) and the one function that enforces the
// motion limits on it, used by every controller and recovery behaviour so none can exceed them.
#pragma once

#include <cmath>

#include "core/geometry.hpp"
#include "core/robot.hpp"

namespace pp::control {

struct Twist {
  double vx = 0.0;  // m/s, forward
  double vy = 0.0;  // m/s, left
  double w = 0.0;   // rad/s, counter-clockwise
};

inline double speed(const Twist& t) noexcept { return std::hypot(t.vx, t.vy); }

struct MotionLimits {
  double max_speed = robot::kMaxSpeed;    // magnitude of (vx, vy)
  double max_turn = robot::kMaxTurnRate;  // |w|
  double accel = 1.0;                     // m/s^2, magnitude of the change of (vx, vy)
  double turn_accel = 3.0;                // rad/s^2
};

// Moves from `current` towards `desired` by at most accel*dt (translation, as a vector) and
// turn_accel*dt (rotation), then clips |(vx, vy)| to min(max_speed, speed_cap) and |w| to max_turn.
// The hard limits win: when current is above a new cap (a person stepped close), the output obeys
// the cap even if that decelerates faster than accel. Non-finite input gives a stop.
Twist limit_twist(const Twist& desired, const Twist& current, double dt, const MotionLimits& limits,
                  double speed_cap) noexcept;

// The pose reached after holding `v` for t seconds, in the frame the robot started in (exact arc).
inline Pose2 integrate_twist(const Twist& v, double t) noexcept {
  const double th = v.w * t;
  double a, b;  // sin(th)/w and (1 - cos(th))/w
  if (std::fabs(th) < 1e-4) {
    a = t * (1.0 - th * th / 6.0);
    b = t * th * 0.5;
  } else {
    a = std::sin(th) / v.w;
    b = (1.0 - std::cos(th)) / v.w;
  }
  return {a * v.vx - b * v.vy, b * v.vx + a * v.vy, th};
}

}  // namespace pp::control
