// What the safety monitor did this cycle and why.
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

enum class SafetyState : uint8_t { ok, limiting, stopping, stopped };

enum class SafetyReason : uint8_t {
  none,
  speed_limit,        // request above the speed or turn-rate limit, clipped
  accel_limit,        // request changed faster than the acceleration limits
  dynamic_near,       // dynamic object within 0.8 m (or Obstacles stale): 0.3 m/s
  clearance,          // footprint sweep would come closer than 5 cm: scaled or stopped
  scan_stale,
  scan_invalid,       // frozen scan, too many bad beams
  odom_stale,
  odom_jump,
  command_stale,      // no request for 0.2 s
  command_invalid,    // NaN/inf or absurd request
  heartbeat_missed,
  deadline_misses,
};

struct SafetyStatus {
  Header header;
  SafetyState state = SafetyState::ok;
  SafetyReason reason = SafetyReason::none;
  double scale = 1.0;           // fraction of the request let through
  double min_clearance = 0.0;   // nearest laser point to the footprint (m)
  double vx = 0.0;              // the command sent to the base
  double vy = 0.0;
  double w = 0.0;
  uint32_t active_faults = 0;   // bit i set: SafetyReason i is active
};

}  // namespace pp::msgs
