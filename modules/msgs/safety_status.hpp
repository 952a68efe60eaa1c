// What the safety monitor did this cycle and why.
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

enum class SafetyState : uint8_t { ok, limiting, stopping, stopped };

enum class SafetyReason : uint8_t {
  none,
  speed_limit,   // request above the speed or turn-rate limit, clipped
  accel_limit,   // request changed faster than the acceleration limits
  dynamic_near,  // dynamic object within 0.8 m (or Obstacles stale): 0.3 m/s
  clearance,     // footprint sweep would come closer than 5 cm: scaled or stopped
  scan_stale,
  scan_invalid,  // frozen scan, too many bad beams
  odom_stale,
  odom_jump,
  command_stale,    // no request for 0.2 s
  command_invalid,  // NaN/inf or absurd request
  heartbeat_missed,
  deadline_misses,
  foreign_publisher,  // samples on base/cmd, base/scan or base/odom from a stranger, or a second
                      // request publisher: refused (never obeyed), reported for a second
};

struct SafetyStatus {
  Header header;
  SafetyState state = SafetyState::ok;
  SafetyReason reason = SafetyReason::none;
  double scale = 1.0;          // fraction of the request let through
  double min_clearance = 0.0;  // nearest laser point to the footprint (m)
  double vx = 0.0;             // the command sent to the base
  double vy = 0.0;
  double w = 0.0;
  uint32_t active_faults = 0;  // bit i set: SafetyReason i is active
  // Samples refused since start, by topic: base/cmd not from this monitor (the base obeys only its
  // monitor), base/scan and base/odom not from the base, requests not from the request's owner.
  uint32_t refused_commands = 0;
  uint32_t refused_scans = 0;
  uint32_t refused_odometry = 0;
  uint32_t refused_requests = 0;
};

inline const char* to_string(SafetyState s) noexcept {
  switch (s) {
    case SafetyState::ok:
      return "ok";
    case SafetyState::limiting:
      return "limiting";
    case SafetyState::stopping:
      return "stopping";
    case SafetyState::stopped:
      return "stopped";
  }
  return "?";
}

inline const char* to_string(SafetyReason r) noexcept {
  switch (r) {
    case SafetyReason::none:
      return "none";
    case SafetyReason::speed_limit:
      return "speed_limit";
    case SafetyReason::accel_limit:
      return "accel_limit";
    case SafetyReason::dynamic_near:
      return "dynamic_near";
    case SafetyReason::clearance:
      return "clearance";
    case SafetyReason::scan_stale:
      return "scan_stale";
    case SafetyReason::scan_invalid:
      return "scan_invalid";
    case SafetyReason::odom_stale:
      return "odom_stale";
    case SafetyReason::odom_jump:
      return "odom_jump";
    case SafetyReason::command_stale:
      return "command_stale";
    case SafetyReason::command_invalid:
      return "command_invalid";
    case SafetyReason::heartbeat_missed:
      return "heartbeat_missed";
    case SafetyReason::deadline_misses:
      return "deadline_misses";
    case SafetyReason::foreign_publisher:
      return "foreign_publisher";
  }
  return "?";
}

}  // namespace pp::msgs
