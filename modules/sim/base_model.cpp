// Base kinematics. The wheel model: wheel i drives along u_i (angles 0, 120, 240 degrees) at
// distance R from the centre, so its surface speed is u_i . (vx, vy) - R w. With sum(u_i) = 0 and
// sum(u_i u_i^T) = 3/2 I the inverse is (vx, vy) = 2/3 sum(u_i s_i), w = -sum(s_i) / (3 R).
#include "sim/base_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"

namespace pp::sim {
namespace {

constexpr double kSqrt3Half = 0.86602540378443864676;
constexpr Vec2 kWheelDir[3] = {{1.0, 0.0}, {-0.5, kSqrt3Half}, {-0.5, -kSqrt3Half}};

// Moves `value` toward `target` by at most `step` (step <= 0: jump).
double approach(double value, double target, double step) noexcept {
  if (step <= 0.0) return target;
  return value + std::clamp(target - value, -step, step);
}

}  // namespace

Twist clip_command(Twist cmd, double max_speed, double max_turn_rate) noexcept {
  if (!std::isfinite(cmd.vx) || !std::isfinite(cmd.vy) || !std::isfinite(cmd.w)) return Twist{};
  const double speed = std::hypot(cmd.vx, cmd.vy);
  if (max_speed > 0.0 && speed > max_speed) {
    const double s = max_speed / speed;
    cmd.vx *= s;
    cmd.vy *= s;
  }
  if (max_turn_rate > 0.0) cmd.w = std::clamp(cmd.w, -max_turn_rate, max_turn_rate);
  return cmd;
}

BaseModel::BaseModel(const SimParams& p) noexcept
    : max_speed_(p.max_speed),
      max_turn_rate_(p.max_turn_rate),
      max_linear_accel_(p.max_linear_accel),
      max_angular_accel_(p.max_angular_accel),
      dead_man_ns_(static_cast<int64_t>(std::llround(p.dead_man_s * 1e9))),
      keep_last_command_(p.keep_last_command),
      wheel_distance_(p.wheel_distance_m) {}

bool BaseModel::command(Twist cmd, int64_t t_ns) noexcept {
  const bool finite = std::isfinite(cmd.vx) && std::isfinite(cmd.vy) && std::isfinite(cmd.w);
  command_ = clip_command(cmd, max_speed_, max_turn_rate_);
  has_command_ = true;
  last_command_ns_ = t_ns;
  return finite;
}

bool BaseModel::dead_man_active(int64_t t_ns) const noexcept {
  if (keep_last_command_) return !has_command_;
  return !has_command_ || t_ns - last_command_ns_ > dead_man_ns_;
}

Twist BaseModel::step(int64_t t_ns, double dt) noexcept {
  const Twist target = dead_man_active(t_ns) ? Twist{} : command_;
  // The translational limit acts on the velocity vector, so the direction of a change is kept.
  const double dvx = target.vx - ideal_.vx, dvy = target.vy - ideal_.vy;
  const double dv = std::hypot(dvx, dvy);
  const double max_dv = max_linear_accel_ * dt;
  if (max_linear_accel_ <= 0.0 || dv <= max_dv) {
    ideal_.vx = target.vx;
    ideal_.vy = target.vy;
  } else {
    ideal_.vx += dvx * (max_dv / dv);
    ideal_.vy += dvy * (max_dv / dv);
  }
  ideal_.w = approach(ideal_.w, target.w, max_angular_accel_ * dt);
  return ideal_;
}

Twist BaseModel::distort(Twist ideal) const noexcept {
  if (factors_[0] == 1.0 && factors_[1] == 1.0 && factors_[2] == 1.0) return ideal;
  double vx = 0.0, vy = 0.0, sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double s = (kWheelDir[i].x * ideal.vx + kWheelDir[i].y * ideal.vy - wheel_distance_ * ideal.w) * factors_[i];
    vx += kWheelDir[i].x * s;
    vy += kWheelDir[i].y * s;
    sum += s;
  }
  return {vx * (2.0 / 3.0), vy * (2.0 / 3.0), -sum / (3.0 * wheel_distance_)};
}

}  // namespace pp::sim
