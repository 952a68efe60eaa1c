// Every limit and watchdog deadline of the safety monitor, with the defaults from the PICO facts.
// The configuration reader fills one of these from config/picopilot.yaml, with the ranges each
// key is declared with (modules/app/config_sections.cpp). The program starts from
// system::pico_safety_params() (these with PICO's speed margins and 6 cm), which equals the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "msgs/safety_status.hpp"
#include "safety/footprint_sweep.hpp"

namespace pp::safety {

// Bit of a SafetyReason in SafetyStatus::active_faults and in SafetyParams::latching_faults.
constexpr uint32_t reason_bit(msgs::SafetyReason r) noexcept { return 1u << static_cast<uint32_t>(r); }

struct SafetyParams {
  // Limits on the command.
  double max_speed = 0.5;            // m/s, magnitude of (vx, vy)
  double max_turn = 1.2;             // rad/s
  double max_accel = 1.0;            // m/s^2 while speeding up
  double max_brake = 2.0;            // m/s^2 while slowing down; also the deceleration the sweep assumes
  double max_angular_accel = 3.0;    // rad/s^2 while speeding up
  double max_angular_brake = 6.0;    // rad/s^2 while slowing down; also assumed by the sweep
  double fault_brake = 2.0;          // m/s^2 of the stop ramp after a fault (>= max_brake)
  double fault_angular_brake = 6.0;  // rad/s^2 of the stop ramp after a fault (>= max_angular_brake)
  double dynamic_speed = 0.3;        // m/s while a dynamic obstacle is within dynamic_radius
  double dynamic_radius = 0.8;       // m, from the robot centre (msgs::Obstacle::distance)
  double obstacles_max_age = 0.25;   // s; older (or none yet): assume a dynamic obstacle is near
  double max_unseen_speed = 0.2;     // m/s backwards (vx < 0): the laser sees only +-2 rad, not behind
  double absurd_factor = 10.0;       // a request beyond this times a limit is invalid, not clipped

  // The 5 cm stop.
  Footprint footprint{};            // x [-0.1, 0.1], y [-0.2, 0.2]
  double min_clearance = 0.05;      // m
  double sweep_resolution = 0.002;  // m: max motion of a footprint point between two sweep samples
  double min_scale = 0.01;          // a clearance scale below this stops the robot
  double self_hit_depth = 0.02;     // m: beams ending deeper inside the footprint are not obstacles
  bool compensate_motion = true;    // move the scan to the present with odometry (else: scan age as reaction)
  double actuation_delay = 0.0;     // s: added to the reaction time (base latency)
  bool rotate_when_blocked = true;  // blocked twist: try its rotation alone, then its translation alone
  double max_sight_age = 0.5;       // s: points older than this allow no motion at all (a fault's stop
                                    // ramp, after the scan went bad, must be over by then)
  // Behind the robot (|bearing| beyond the laser's field of view) the footprint keeps min_clearance +
  // memory_margin from the returns it remembers there, and backs up only into space seen before (by the
  // laser or by the body itself), as far from the cells it has never seen: the memory holds one return
  // per 2 cm cell (half its diagonal: 1.4 cm) with the laser's noise (+-1 cm) in it, where a live scan
  // has dense beams. See start_turning_radius() for the one thing assumed at start-up.
  double memory_margin = 0.02;  // m

  // Watchdogs (ages are against the message header stamps).
  double cycle_period = 0.01;    // s, the monitor's timer period
  double scan_max_age = 0.0667;  // s: 2 laser periods (and 33 us)
  double odom_max_age = 0.1;     // s: 3 odometry periods
  double command_max_age =
      0.08;  // s: 2.4 scans, 2 of the controller's fallback periods; a stall is caught within 90 ms
  double heartbeat_max_age = 0.25;  // s without a heartbeat, or without the thread's cycle count moving;
                                    // must exceed the health publishing period plus the thread's period
  std::vector<std::string> watched_threads{"control", "localization"};  // at most kMaxWatched
  uint32_t max_deadline_misses = 3;  // more than this many within deadline_window: fault (< 64)
  double deadline_window = 1.0;      // s
  uint32_t frozen_scan_limit = 2;    // more than this many identical successors of a scan: frozen
  double min_valid_fraction = 0.8;   // of the beams must be finite (a return or a "no return"); else invalid
  uint32_t min_returns = 10;         // fewer beams returning an obstacle point: invalid (nothing in 10 m)
  double odom_jump_speed = 1.0;      // m/s: faster apparent motion between two odometry samples is a jump
  double odom_jump_distance = 0.02;  // m allowed on top of odom_jump_speed * dt
  double odom_jump_turn_rate = 3.0;  // rad/s
  double odom_jump_angle = 0.1;      // rad allowed on top of odom_jump_turn_rate * dt
  double recovery_hold = 0.5;        // s a fault must stay clear before the robot may move again
  uint32_t latching_faults = 0;      // reason_bit()s of faults that never recover (until clear_latched)
};

constexpr std::size_t kMaxWatched = 8;
constexpr std::size_t kThreadNameSize = 32;  // as msgs::ThreadHealth::name

}  // namespace pp::safety
