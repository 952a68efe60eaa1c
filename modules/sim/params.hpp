// The simulator's tunable parameters (base limits, dead-man, laser, odometry drift, injected faults).
// Defaults model PICO as pico-facts.md describes it; the fields marked "original" reproduce the
// course simulator where our default deliberately differs.
#pragma once

#include <cstdint>

#include "core/robot.hpp"

namespace pp::sim {

// A twist in the robot frame: m/s, m/s, rad/s.
struct Twist {
  double vx = 0.0;
  double vy = 0.0;
  double w = 0.0;
};

// What a beam that hits nothing (or only beyond range_max) reports.
enum class NoReturn {
  zero,        // 0.0, as the original simulator (below range_min: "no return")
  infinity,    // +inf
  beyond_max,  // range_max + 1
};

struct SimParams {
  int64_t substep_ns = 1'000'000;  // integration step of the base and of every moving object

  // Base. A limit <= 0 means unlimited (the original simulator applied commands instantly).
  double max_speed = robot::kMaxSpeed;         // m/s, magnitude of (vx, vy) is clipped to this
  double max_turn_rate = robot::kMaxTurnRate;  // rad/s, |w| is clipped to this
  double max_linear_accel = 2.0;               // m/s^2, on the (vx, vy) vector in the robot frame
  double max_angular_accel = 6.0;              // rad/s^2
  double dead_man_s = 0.2;                     // no command for longer than this -> decelerate to a stop
  bool keep_last_command = false;              // original: apply the last command forever

  // Laser (at the base centre).
  int beams = robot::kLaserBeams;  // at most msgs::LaserScan::kMaxBeams
  double angle_min = robot::kLaserAngleMin;
  double angle_max = robot::kLaserAngleMax;
  double range_min = robot::kLaserRangeMin;
  double range_max = robot::kLaserRangeMax;
  double range_noise_sigma = 0.005;  // m; "about +-0.01 m" read as a 2-sigma band
  NoReturn no_return = NoReturn::zero;
  double grid_cell_m = 0.25;  // ray casting acceleration grid

  // Odometry drift: three omni wheels whose speeds are off by 1 + U(-max, max), re-drawn every period.
  double wheel_factor_max = 0.002;     // 0 disables the drift (odometry == truth relative to start)
  double wheel_factor_period_s = 6.0;  // the original re-drew them when the wall-clock second % 6 == 0
  double wheel_distance_m = 0.1;       // wheel distance from the centre (as the original)
  // Extra random-walk noise on the reported odometry, added per reported sample:
  // sigma = coefficient * sqrt(distance or angle travelled since the previous sample).
  double odom_noise_xy = 0.0;     // m / sqrt(m)
  double odom_noise_theta = 0.0;  // rad / sqrt(rad)

  // Actors pause while the robot centre is closer than their half-diagonal + this margin (the
  // original simulator did this with 0.3 m); a negative value disables pausing.
  double actor_pause_margin_m = 0.3;

  // Random start (scenario start: random): footprint at least this far from anything.
  double start_clearance_m = 0.1;
  int start_attempts = 10000;

  // Injected obstacles (scenario faults person_in_front / box_in_path); a fault's magnitude > 0
  // overrides the gap. Gaps are from the footprint's edge along the direction of travel.
  double person_in_front_gap_m = 0.3;
  double person_in_front_radius_m = 0.2;
  double box_in_path_gap_m = 0.6;
  double box_in_path_size_m = 0.4;
};

}  // namespace pp::sim
