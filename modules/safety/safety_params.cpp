// Validation of SafetyParams: a configuration may tighten the robot's limits, never loosen them.
#include "safety/safety_params.hpp"

#include <cmath>
#include <sstream>

#include "core/robot.hpp"

namespace pp::safety {
namespace {

using msgs::SafetyReason;

// Appends a message when value is not within [lo, hi] (or not finite).
void check(std::ostringstream& errors, const char* key, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    errors << "safety." << key << " = " << value << " is outside [" << lo << ", " << hi << "]; ";
  }
}

constexpr uint32_t kFaultBits =
    reason_bit(SafetyReason::scan_stale) | reason_bit(SafetyReason::scan_invalid) |
    reason_bit(SafetyReason::odom_stale) | reason_bit(SafetyReason::odom_jump) |
    reason_bit(SafetyReason::command_stale) | reason_bit(SafetyReason::command_invalid) |
    reason_bit(SafetyReason::heartbeat_missed) | reason_bit(SafetyReason::deadline_misses);

}  // namespace

Result<SafetyParams> validate_safety_params(const SafetyParams& p) {
  std::ostringstream e;
  constexpr double kBig = 1e6;
  check(e, "max_speed", p.max_speed, 0.0, robot::kMaxSpeed);
  check(e, "max_turn", p.max_turn, 0.0, robot::kMaxTurnRate);
  check(e, "max_accel", p.max_accel, 1e-3, kBig);
  check(e, "max_brake", p.max_brake, 1e-3, kBig);
  check(e, "max_angular_accel", p.max_angular_accel, 1e-3, kBig);
  check(e, "max_angular_brake", p.max_angular_brake, 1e-3, kBig);
  check(e, "fault_brake", p.fault_brake, p.max_brake, kBig);
  check(e, "fault_angular_brake", p.fault_angular_brake, p.max_angular_brake, kBig);
  check(e, "dynamic_speed", p.dynamic_speed, 0.0, robot::kMaxSpeedNearDynamic);
  check(e, "dynamic_radius", p.dynamic_radius, robot::kDynamicRadius, kBig);
  check(e, "obstacles_max_age", p.obstacles_max_age, 1e-3, kBig);
  check(e, "max_unseen_speed", p.max_unseen_speed, 0.0, robot::kMaxSpeed);
  check(e, "absurd_factor", p.absurd_factor, 1.0, kBig);
  check(e, "footprint.x_min", p.footprint.x_min, -10.0, -1e-3);
  check(e, "footprint.x_max", p.footprint.x_max, 1e-3, 10.0);
  check(e, "footprint.y_min", p.footprint.y_min, -10.0, -1e-3);
  check(e, "footprint.y_max", p.footprint.y_max, 1e-3, 10.0);
  check(e, "min_clearance", p.min_clearance, robot::kMinClearance, 1.0);
  check(e, "sweep_resolution", p.sweep_resolution, 1e-4, 0.05);
  check(e, "min_scale", p.min_scale, 0.0, 0.5);
  check(e, "self_hit_depth", p.self_hit_depth, 0.0, 1.0);
  check(e, "max_sight_age", p.max_sight_age, p.scan_max_age, 10.0);
  check(e, "actuation_delay", p.actuation_delay, 0.0, 1.0);
  check(e, "cycle_period", p.cycle_period, 1e-4, 0.1);
  check(e, "scan_max_age", p.scan_max_age, 1e-3, 10.0);
  check(e, "odom_max_age", p.odom_max_age, 1e-3, 10.0);
  check(e, "command_max_age", p.command_max_age, 1e-3, 10.0);
  check(e, "heartbeat_max_age", p.heartbeat_max_age, 1e-3, 10.0);
  check(e, "max_deadline_misses", p.max_deadline_misses, 0.0, 63.0);
  check(e, "deadline_window", p.deadline_window, 1e-3, 100.0);
  check(e, "frozen_scan_limit", p.frozen_scan_limit, 1.0, 1000.0);
  check(e, "min_valid_fraction", p.min_valid_fraction, 1e-3, 1.0);
  check(e, "odom_jump_speed", p.odom_jump_speed, p.max_speed, kBig);
  check(e, "odom_jump_distance", p.odom_jump_distance, 0.0, 10.0);
  check(e, "odom_jump_turn_rate", p.odom_jump_turn_rate, p.max_turn, kBig);
  check(e, "odom_jump_angle", p.odom_jump_angle, 0.0, 2.0 * kPi);
  check(e, "recovery_hold", p.recovery_hold, 0.0, 100.0);
  if (p.watched_threads.size() > kMaxWatched) {
    e << "safety.watched_threads has " << p.watched_threads.size() << " names, at most " << kMaxWatched << "; ";
  }
  for (std::size_t i = 0; i < p.watched_threads.size(); ++i) {
    const auto& name = p.watched_threads[i];
    if (name.empty() || name.size() >= kThreadNameSize) {
      e << "safety.watched_threads[" << i << "] = \"" << name << "\" must have 1 to " << kThreadNameSize - 1
        << " characters; ";
    }
  }
  if ((p.latching_faults & ~kFaultBits) != 0) {
    e << "safety.latching_faults = " << p.latching_faults << " names a reason that is not a fault (allowed mask "
      << kFaultBits << "); ";
  }
  const std::string text = e.str();
  if (!text.empty()) return Error{text.substr(0, text.size() - 2)};
  return p;
}

}  // namespace pp::safety
