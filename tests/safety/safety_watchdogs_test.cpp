// Watchdogs: every fault stops the robot (braking at the configured deceleration, never toward an
// obstacle), names its reason, and lets the robot go again only after the fault has been clear for the
// hold time; latching faults stay until cleared by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "safety_test_world.hpp"

using namespace pp;
using namespace pp::safety;
using namespace pp::safety::test;
using Catch::Matchers::WithinAbs;
using msgs::SafetyReason;
using msgs::SafetyState;

namespace {

bool has(const msgs::SafetyStatus& s, SafetyReason r) { return (s.active_faults & reason_bit(r)) != 0; }

// Cruising at 0.5 m/s along x in a 9 m room, every input flowing.
World cruising(const SafetyParams& p = SafetyParams{}) {
  World w(p);
  w.walls = room(-4.5, -4.5, 4.5, 4.5);
  w.pose = {-3.5, 0.0, 0.0};
  w.request = {0.5, 0.0, 0.0};
  w.run(1.0);
  REQUIRE(w.speed() == Approx(0.5));
  REQUIRE(w.status.state == SafetyState::ok);
  return w;
}

struct Stop {
  double detected_after = -1.0;  // s from the fault until the reason showed
  double stopped_after = -1.0;   // s from the fault until the output was zero
  double max_decel = 0.0;        // m/s^2 between monitor steps
};

// Runs in 10 ms slices after a fault until stopped (or `limit` seconds), recording the ramp.
Stop watch_stop(World& w, SafetyReason reason, double limit = 1.0) {
  Stop s;
  w.max_decel = 0.0;
  for (int i = 1; i <= static_cast<int>(limit * 100); ++i) {
    w.run(0.01);
    s.max_decel = w.max_decel;
    if (s.detected_after < 0 && w.status.reason == reason) s.detected_after = i * 0.01;
    if (s.stopped_after < 0 && w.speed() == 0.0 && w.velocity.w == 0.0) {
      s.stopped_after = i * 0.01;
      break;
    }
  }
  return s;
}

// The fault is cleared now: the robot stays put for the hold time, then drives again.
void check_recovery(World& w, SafetyReason reason, double hold = 0.5) {
  w.run(hold - 0.1);
  CHECK(w.speed() == 0.0);
  CHECK(w.status.reason == reason);  // still held
  w.run(0.3);
  CHECK(w.speed() > 0.0);
  CHECK_FALSE(has(w.status, reason));
}

void check_safe_stop(const Stop& s, double detect_within) {
  CHECK(s.detected_after > 0.0);
  CHECK(s.detected_after <= detect_within);
  CHECK(s.stopped_after > 0.0);
  CHECK(s.stopped_after <= detect_within + 0.25 + 0.02);  // 0.5 m/s at 2 m/s^2 takes 0.25 s
  CHECK(s.max_decel <= 2.0 + 1e-6);                       // ramped at max_brake, never a jump
  CHECK(s.max_decel >= 2.0 - 1e-6);                       // and not slower than that
}

}  // namespace

TEST_CASE("before any input the monitor holds the robot still", "[safety][watchdog]") {
  SafetyMonitor m{SafetyParams{}};
  msgs::SafetyStatus st;
  const msgs::BaseCommand c = m.step(1000, st);
  CHECK(c.vx == 0.0);
  CHECK(c.vy == 0.0);
  CHECK(c.w == 0.0);
  CHECK(c.source == msgs::CommandSource::safety);
  CHECK(c.header.stamp_ns == 1000);
  CHECK(c.header.seq == 1);
  CHECK(st.state == SafetyState::stopped);
  CHECK(st.reason == SafetyReason::scan_stale);
  CHECK(st.header.seq == 1);
  for (SafetyReason r : {SafetyReason::scan_stale, SafetyReason::odom_stale, SafetyReason::command_stale,
                         SafetyReason::heartbeat_missed}) {
    CHECK(has(st, r));
  }
  CHECK(std::isinf(st.min_clearance));
  CHECK(m.step(2000, st).header.seq == 2);
}

TEST_CASE("laser dropout: scan older than 2 periods stops the robot, then it recovers", "[safety][watchdog]") {
  World w = cruising();
  w.send_scans = false;
  const Stop s = watch_stop(w, SafetyReason::scan_stale);
  check_safe_stop(s, 2.0 / 30.0 + 0.034);  // last scan up to one period before the fault
  CHECK(w.status.state == SafetyState::stopped);
  w.run(0.5);
  CHECK(w.speed() == 0.0);
  w.send_scans = true;
  w.run(0.04);  // first scan back
  check_recovery(w, SafetyReason::scan_stale);
}

TEST_CASE("sight older than max_sight_age allows no motion at all", "[safety][watchdog]") {
  SafetyParams p;
  p.max_sight_age = 0.1;
  p.scan_max_age = 0.1;
  World w = cruising(p);
  const int64_t last_scan = w.next_scan - w.scan_period;
  w.send_scans = false;
  while (w.speed() > 0.0 && w.now < last_scan + 1'000'000'000LL) w.run(0.001);
  // Stopped by the cut (from well above zero: the 2 m/s^2 ramp alone would take 0.25 s).
  CHECK(w.now - last_scan <= 100'000'000LL + 11'000'000LL);
  CHECK(w.max_decel > 10.0);
}

TEST_CASE("no sight near a wall: the stop ramp never drives into what was last seen", "[safety][watchdog]") {
  World w;
  w.walls = room(-4.5, -4.5, 1.0, 4.5);
  w.request = {0.5, 0.0, 0.0};
  w.run(1.9);  // about 0.75 m travelled, still fast, wall approaching
  REQUIRE(w.speed() > 0.3);
  w.send_scans = false;
  w.run(3.0);
  CHECK(w.speed() == 0.0);
  CHECK(w.status.reason == SafetyReason::scan_stale);
  CHECK(w.min_clearance >= 0.05);
}

TEST_CASE("NaN, inf and zero ranges: an invalid scan stops the robot", "[safety][watchdog]") {
  for (double fraction : {1.0, 0.3}) {
    World w = cruising();
    w.nan_fraction = fraction;
    const Stop s = watch_stop(w, SafetyReason::scan_invalid);
    check_safe_stop(s, 0.034 + 0.01);  // the next scan
    w.nan_fraction = 0.0;
    w.run(0.034);
    check_recovery(w, SafetyReason::scan_invalid);
  }
  // A few bad beams are tolerated (80 % must be finite).
  World w = cruising();
  w.nan_fraction = 0.15;
  w.run(0.5);
  CHECK(w.speed() == Approx(0.5));
  CHECK(w.status.state == SafetyState::ok);
  // "Nothing hit" comes back as 0 (the course simulator): open space is not an obstacle at 0 m,
  // but a laser that sees nothing at all is no sight.
  World z = cruising();
  z.walls.clear();
  const Stop s = watch_stop(z, SafetyReason::scan_invalid);
  check_safe_stop(s, 0.034 + 0.01);
}

TEST_CASE("frozen laser: identical scans under new stamps stop the robot", "[safety][watchdog]") {
  World w = cruising();
  w.freeze_scan = true;
  // More than frozen_scan_limit (2) repeats: the third repeat, 3 periods after the last real scan.
  const Stop s = watch_stop(w, SafetyReason::scan_invalid);
  check_safe_stop(s, 3 * 0.034 + 0.01);
  w.freeze_scan = false;
  w.run(0.034);
  check_recovery(w, SafetyReason::scan_invalid);
}

TEST_CASE("odometry dropout stops the robot", "[safety][watchdog]") {
  World w = cruising();
  w.send_odometry = false;
  const Stop s = watch_stop(w, SafetyReason::odom_stale);
  check_safe_stop(s, 0.1 + 0.034 + 0.01);
  w.send_odometry = true;
  w.run(0.034);
  check_recovery(w, SafetyReason::odom_stale);
}

TEST_CASE("odometry jump stops the robot; recovers, or stays stopped when latching", "[safety][watchdog]") {
  World w = cruising();
  w.odometry_offset = {0.1, 0.0, 0.0};  // 0.1 m in one 33 ms period: no base does that
  const Stop s = watch_stop(w, SafetyReason::odom_jump);
  check_safe_stop(s, 0.034 + 0.01);
  check_recovery(w, SafetyReason::odom_jump, 0.5 - s.stopped_after + s.detected_after);

  // A heading jump alone counts too.
  World h = cruising();
  h.odometry_offset = {0.0, 0.0, 0.3};
  check_safe_stop(watch_stop(h, SafetyReason::odom_jump), 0.034 + 0.01);

  SafetyParams p;
  p.latching_faults = reason_bit(SafetyReason::odom_jump);
  World l = cruising(p);
  l.odometry_offset = {0.3, 0.0, 0.0};
  check_safe_stop(watch_stop(l, SafetyReason::odom_jump), 0.034 + 0.01);
  l.run(3.0);
  CHECK(l.speed() == 0.0);
  CHECK(l.status.reason == SafetyReason::odom_jump);
  CHECK(l.status.state == SafetyState::stopped);
  l.monitor.clear_latched();
  l.run(0.5);
  CHECK(l.speed() > 0.0);
}

TEST_CASE("a small odometry step within what the base can do is no jump", "[safety][watchdog]") {
  World w = cruising();
  // With the 17 mm driven in a period: within 1 m/s * 33 ms + 2 cm = 53 mm, and 3 rad/s * 33 ms + 0.1 rad.
  w.odometry_offset = {0.02, 0.015, 0.09};
  w.run(0.5);
  CHECK_FALSE(has(w.status, SafetyReason::odom_jump));
  CHECK(w.speed() == Approx(0.5));
}

TEST_CASE("silent controller: no request for command_max_age (0.08 s) stops the robot", "[safety][watchdog]") {
  const double max_age = SafetyParams{}.command_max_age;
  REQUIRE(max_age == 0.08);
  World w = cruising();
  w.send_requests = false;  // the last request (0.5 m/s) is not repeated
  const Stop s = watch_stop(w, SafetyReason::command_stale);
  check_safe_stop(s, max_age + 0.02);
  CHECK(s.detected_after >= max_age - 0.01);  // not before the deadline
  w.send_requests = true;
  w.run(0.01);
  check_recovery(w, SafetyReason::command_stale);
}

TEST_CASE("invalid request: NaN stops the robot until valid requests return", "[safety][watchdog]") {
  World w = cruising();
  w.request = {std::nan(""), 0.0, 0.0};
  const Stop s = watch_stop(w, SafetyReason::command_invalid);
  check_safe_stop(s, 0.02);
  w.request = {0.5, 0.0, 0.0};
  w.run(0.01);
  check_recovery(w, SafetyReason::command_invalid);
}

TEST_CASE("the stop ramp after a fault can be configured steeper than normal braking", "[safety][watchdog]") {
  SafetyParams p;
  p.fault_brake = 5.0;  // 0.5 m/s -> 0 in 0.1 s
  World w = cruising(p);
  w.send_requests = false;
  const Stop s = watch_stop(w, SafetyReason::command_stale);
  CHECK(s.max_decel <= 5.0 + 1e-6);
  CHECK(s.max_decel >= 5.0 - 1e-6);
  CHECK(s.stopped_after - s.detected_after <= 0.1 + 0.011);
  // Normal braking (a request to slow down) still uses max_brake.
  World n = cruising(p);
  n.request = {};
  n.max_decel = 0.0;
  n.run(0.5);
  CHECK(n.max_decel <= 2.0 + 1e-6);
}

TEST_CASE("missed heartbeat of a watched thread stops the robot", "[safety][watchdog]") {
  World w = cruising();
  w.send_control_heartbeat = false;  // control still sends requests, but its thread health is silent
  const Stop s = watch_stop(w, SafetyReason::heartbeat_missed);
  check_safe_stop(s, 0.25 + 0.02);
  w.send_control_heartbeat = true;
  w.run(0.01);
  check_recovery(w, SafetyReason::heartbeat_missed);
  // A stalled thread whose heartbeats still come (from the health publisher): its cycle count stops.
  World st = cruising();
  st.control_stalled = true;
  check_safe_stop(watch_stop(st, SafetyReason::heartbeat_missed), 0.25 + 0.02);
  st.control_stalled = false;
  st.run(0.01);
  check_recovery(st, SafetyReason::heartbeat_missed);
  // Threads that are not watched do not matter.
  SafetyParams p;
  p.watched_threads = {"localization"};
  World u = cruising(p);
  u.send_control_heartbeat = false;
  u.run(1.0);
  CHECK(u.speed() == Approx(0.5));
}

TEST_CASE("repeated deadline misses of a watched thread stop the robot", "[safety][watchdog]") {
  World a = cruising();
  a.control_misses = 3;  // 3 new misses within the window: at the limit (more than 3 is a fault)
  a.run(0.5);
  CHECK(a.speed() == Approx(0.5));
  a.control_misses = 4;  // the 4th within the 1 s window
  check_safe_stop(watch_stop(a, SafetyReason::deadline_misses), 0.02);

  World w = cruising();
  const int64_t fault = w.now;
  w.control_misses = 4;  // 4 at once
  check_safe_stop(watch_stop(w, SafetyReason::deadline_misses), 0.02);
  // No more misses: they must first leave the 1 s window, then the hold time must pass.
  w.run((fault + 1'010'000'000LL - w.now) * 1e-9);
  CHECK(w.speed() == 0.0);
  CHECK(w.status.reason == SafetyReason::deadline_misses);
  check_recovery(w, SafetyReason::deadline_misses);

  // Misses spread thinly (one every 0.4 s) never reach 4 within a second.
  World t = cruising();
  for (int i = 0; i < 10; ++i) {
    ++t.control_misses;
    t.run(0.4);
    CHECK_FALSE(has(t.status, SafetyReason::deadline_misses));
  }
  CHECK(t.speed() > 0.0);
}

TEST_CASE("several faults: all are flagged, the most important is the reason", "[safety][watchdog]") {
  World w = cruising();
  w.send_scans = false;
  w.send_requests = false;
  w.run(0.5);
  CHECK(has(w.status, SafetyReason::scan_stale));
  CHECK(has(w.status, SafetyReason::command_stale));
  CHECK(w.status.reason == SafetyReason::scan_stale);
  w.send_scans = true;
  w.run(0.6);  // scan back and held long enough; requests still missing
  CHECK(w.status.reason == SafetyReason::command_stale);
  CHECK_FALSE(has(w.status, SafetyReason::scan_stale));
}

TEST_CASE("a heartbeat or request stamped far in the future is not trusted", "[safety][watchdog]") {
  World w = cruising();
  msgs::BaseCommand r;
  r.header.stamp_ns = w.now + 5'000'000'000LL;  // clock mix-up: 5 s ahead
  r.vx = 0.5;
  w.send_requests = false;
  w.monitor.on_request(r);
  const Stop s = watch_stop(w, SafetyReason::command_stale);
  CHECK(s.detected_after > 0.0);
  CHECK(s.detected_after <= 0.02);
}
