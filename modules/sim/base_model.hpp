// The holonomic base: what happens to a velocity command before it moves the robot. Clipping to the
// limits, acceleration limits, the dead-man timeout, and the three omni wheels whose speed errors
// make the true motion differ from the ideal one that odometry reports.
//
// Which way round the drift goes (as the original simulator): the base turns the command into
// ideal wheel speeds; the wheels then really turn at speed * (1 + e_i) with e_i ~ U(-max, max).
// Odometry integrates the ideal twist (what the wheels were told to do), the robot moves with the
// distorted one. The difference is a twist error that stays constant for a whole re-draw period,
// so it integrates into a drift of position and heading instead of averaging out as white noise
// would; the heading error then bends every later straight line, the dominant drift.
#pragma once

#include <array>
#include <cstdint>

#include "sim/params.hpp"

namespace pp::sim {

// Clips the magnitude of (vx, vy) to max_speed and |w| to max_turn_rate (a limit <= 0: none).
// A non-finite component makes the whole command a stop.
Twist clip_command(Twist cmd, double max_speed, double max_turn_rate) noexcept;

class BaseModel {
 public:
  explicit BaseModel(const SimParams& params) noexcept;

  // A new command at time t_ns (clipped; non-finite -> stop). Returns false when it was non-finite.
  bool command(Twist cmd, int64_t t_ns) noexcept;

  // Advances the ideal base velocity over one substep that starts at t_ns and lasts dt seconds:
  // dead-man (target zero once no command came for longer than dead_man_s), then the acceleration
  // limits. Returns the ideal twist to apply during the substep.
  Twist step(int64_t t_ns, double dt) noexcept;

  // The base is blocked (contact): it stops at once.
  void stall() noexcept { ideal_ = Twist{}; }

  // The motion the wheels really produce for an ideal twist.
  Twist distort(Twist ideal) const noexcept;

  void set_wheel_factors(const std::array<double, 3>& factors) noexcept { factors_ = factors; }
  const std::array<double, 3>& wheel_factors() const noexcept { return factors_; }

  Twist ideal() const noexcept { return ideal_; }
  Twist last_command() const noexcept { return command_; }
  bool dead_man_active(int64_t t_ns) const noexcept;

 private:
  double max_speed_, max_turn_rate_, max_linear_accel_, max_angular_accel_;
  int64_t dead_man_ns_;
  bool keep_last_command_;
  double wheel_distance_;
  Twist command_;
  Twist ideal_;
  bool has_command_ = false;
  int64_t last_command_ns_ = 0;
  std::array<double, 3> factors_{1.0, 1.0, 1.0};
};

}  // namespace pp::sim
