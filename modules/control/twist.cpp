// Acceleration limiting, then hard clipping of the command.
#include "control/twist.hpp"

#include <algorithm>

namespace pp::control {

Twist limit_twist(const Twist& desired, const Twist& current, double dt, const MotionLimits& limits,
                  double speed_cap) noexcept {
  if (!std::isfinite(desired.vx) || !std::isfinite(desired.vy) || !std::isfinite(desired.w)) return {};
  Twist cur = current;
  if (!std::isfinite(cur.vx) || !std::isfinite(cur.vy) || !std::isfinite(cur.w)) cur = {};
  dt = std::isfinite(dt) ? std::max(dt, 0.0) : 0.0;
  Twist out = desired;
  const double dvx = desired.vx - cur.vx, dvy = desired.vy - cur.vy;
  const double dv = std::hypot(dvx, dvy), dv_max = limits.accel * dt;
  if (dv > dv_max) {
    const double s = dv_max / dv;
    out.vx = cur.vx + s * dvx;
    out.vy = cur.vy + s * dvy;
  }
  const double dw_max = limits.turn_accel * dt;
  out.w = cur.w + std::clamp(desired.w - cur.w, -dw_max, dw_max);
  const double cap = std::max(0.0, std::min(limits.max_speed, speed_cap));
  const double v = std::hypot(out.vx, out.vy);
  if (v > cap) {
    const double s = cap / v;
    out.vx *= s;
    out.vy *= s;
  }
  out.w = std::clamp(out.w, -limits.max_turn, limits.max_turn);
  return out;
}

}  // namespace pp::control
