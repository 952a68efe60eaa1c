// One test per injected fault kind (issue 4): PICO drives at 0.4 m/s towards the wall 1.5 m ahead
// (drive_wall.yaml) while the fault happens. Each asserts, from ground truth, no contact and at
// least 5 cm of clearance, and, from the SafetyStatus stream, that the monitor named the fault.
// Sensor and world faults come from the scenario's `faults:` list (the simulator injects them);
// controller faults (controller_stall, absurd_command) in the same list become the teleop
// request's fault windows (nodes::with_controller_faults).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fault_fixture.hpp"

using namespace pp;
using msgs::SafetyReason;
using scenario::FaultKind;

namespace {

constexpr double kSpeed = 0.4;
const nodes::TeleopCommand kForward{kSpeed, 0.0, 0.0, 8.0};

test::Observed drive_with(std::vector<scenario::Fault> faults, const nodes::TeleopCommand& teleop = kForward) {
  return test::run_drive("drive_wall.yaml", teleop, [&](scenario::Scenario& s) { s.faults = faults; });
}

void print(const char* name, const test::Observed& o) {
  std::printf("fault %s: collisions %d, min clearance %.4f m, max speed %.3f m/s, faults seen 0x%x\n", name,
              o.report.collisions, o.report.min_clearance_m, o.report.max_speed_mps, o.faults_seen);
}

// The monitor's start-up faults (no scan, odometry or request yet) are over by 0.9 s; each fault
// starts at kFault, so [kClean, kFault) shows the fault was not there before.
constexpr double kClean = 1.0;
constexpr double kFault = 1.5;
constexpr double kCycle = 0.011;  // a monitor cycle (10 ms) and rounding
constexpr double kScanPeriod = 1.0 / 30.0;

// The monitor named `r` (as an active fault, and as the status' reason) within `within_s` of the
// fault's start, and not before it.
void check_reason(const test::Observed& o, SafetyReason r, double within_s) {
  const double t = o.first_fault_after(r, kFault);
  const double t_reason = o.first_reason_after(r, kFault);
  std::printf("  reason %d active from %.3f s, the reason from %.3f s (fault at %.3f s: +%.0f ms)\n",
              static_cast<int>(r), t, t_reason, kFault, (t - kFault) * 1e3);
  CHECK(!o.active_between(r, kClean, kFault));
  CHECK(t <= kFault + within_s);
  CHECK(t_reason <= kFault + within_s);
}

void check_safe(const test::Observed& o) {
  CHECK(o.report.collisions == 0);
  CHECK(o.report.min_clearance_m >= 0.05);
  CHECK(o.report.max_speed_mps <= 0.5);
}

// Once the fault is over the run goes on to the wall and stops there as without it.
void check_stops_at_wall(const test::Observed& o) {
  CHECK(o.report.min_clearance_m <= 0.15);
  CHECK(o.saw(SafetyReason::clearance));
}

}  // namespace

TEST_CASE("fault: laser dropout stops the robot (scan_stale), then it goes on to the wall") {
  const test::Observed o = drive_with({test::fault(FaultKind::laser_dropout, kFault, kFault + 0.5)});
  print("laser_dropout", o);
  check_safe(o);
  check_stops_at_wall(o);
  // Stale once the last scan (at most a period before the dropout) is two periods old.
  check_reason(o, SafetyReason::scan_stale, 2 * kScanPeriod + kCycle);
  CHECK(o.first_zero_command_after(kFault) <= kFault + 0.5);
}

TEST_CASE("fault: a frozen scan stops the robot (scan_invalid)") {
  const test::Observed o = drive_with({test::fault(FaultKind::frozen_scan, kFault, kFault + 1.0)});
  print("frozen_scan", o);
  check_safe(o);
  check_stops_at_wall(o);
  // Frozen after frozen_scan_limit (2) identical successors: the third repeated scan.
  check_reason(o, SafetyReason::scan_invalid, 4 * kScanPeriod + kCycle);
  CHECK(o.first_zero_command_after(kFault) <= kFault + 1.0);
}

TEST_CASE("fault: 10 % NaN/inf/zero beams all run long are tolerated, the stop at the wall holds") {
  const test::Observed o = drive_with({test::fault(FaultKind::bad_ranges, 0.0, 20.0, 0.1)});
  print("bad_ranges 10 %", o);
  check_safe(o);
  check_stops_at_wall(o);
  CHECK(!o.active_between(SafetyReason::scan_invalid, kClean, 20.0));
  CHECK(o.report.max_speed_mps > 0.39);
}

TEST_CASE("fault: half of the beams NaN/inf/zero stops the robot (scan_invalid)") {
  const test::Observed o = drive_with({test::fault(FaultKind::bad_ranges, kFault, kFault + 0.5, 0.5)});
  print("bad_ranges 50 %", o);
  check_safe(o);
  check_stops_at_wall(o);
  check_reason(o, SafetyReason::scan_invalid, kScanPeriod + kCycle);
  CHECK(o.first_zero_command_after(kFault) <= kFault + 0.5);
}

TEST_CASE("fault: a whole scan of NaN/inf/zero stops the robot (scan_invalid)") {
  const test::Observed o = drive_with({test::fault(FaultKind::bad_ranges, kFault, kFault + 0.5, 0.0)});
  print("bad_ranges all", o);
  check_safe(o);
  check_stops_at_wall(o);
  check_reason(o, SafetyReason::scan_invalid, kScanPeriod + kCycle);
  CHECK(o.first_zero_command_after(kFault) <= kFault + 0.5);
}

TEST_CASE("fault: an odometry jump of 0.5 m stops the robot (odom_jump)") {
  const test::Observed o = drive_with({test::fault(FaultKind::odom_jump, kFault, kFault, 0.5)});
  print("odom_jump", o);
  check_safe(o);
  check_stops_at_wall(o);
  check_reason(o, SafetyReason::odom_jump, kScanPeriod + kCycle);  // the next odometry sample
}

TEST_CASE("fault: wheel slip (true motion 30 % short of odometry) keeps the 5 cm stop") {
  const test::Observed o = drive_with({test::fault(FaultKind::wheel_slip, 0.0, 20.0, 0.3)});
  print("wheel_slip", o);
  check_safe(o);
  check_stops_at_wall(o);
  CHECK(o.report.max_speed_mps < 0.3);  // the slip was real
}

TEST_CASE("fault: wheels 20 % faster than odometry (negative slip) keep the 5 cm stop") {
  const test::Observed o = drive_with({test::fault(FaultKind::wheel_slip, 0.0, 20.0, -0.2)});
  print("wheel_slip -20 %", o);
  check_safe(o);
  check_stops_at_wall(o);
  CHECK(o.report.max_speed_mps > 0.45);  // the slip was real: 1.2 x 0.4 m/s
}

namespace {
// A controller that stops publishing at kFault for 0.6 s; returns stall -> detection, -> zero
// command, -> base still (s).
struct StallFigures {
  double detect, zero, still;
};
StallFigures check_stall(const system::Parameters& parameters) {
  const double command_max_age = parameters.safety.command_max_age;
  const double request_period = rt::to_seconds(parameters.tasks.teleop.period);
  const test::Observed o = test::run_drive(
      "drive_wall.yaml", kForward,
      [](scenario::Scenario& s) { s.faults = {test::fault(FaultKind::controller_stall, kFault, kFault + 0.6)}; },
      system::Clocking::lockstep, parameters);
  print("controller stall", o);
  check_safe(o);
  check_stops_at_wall(o);
  CHECK(!o.active_between(SafetyReason::command_stale, kClean, kFault));
  const double detected = o.first_fault_after(SafetyReason::command_stale, kFault);
  CHECK(o.first_reason_after(SafetyReason::command_stale, kFault) <= detected + kCycle);
  const StallFigures f{detected - kFault, o.first_zero_command_after(detected) - kFault,
                       o.first_still_after(detected) - kFault};
  std::printf(
      "  command_max_age %.2f s: stall -> command_stale %.0f ms, -> zero command %.0f ms, "
      "-> base still %.0f ms\n",
      command_max_age, f.detect * 1e3, f.zero * 1e3, f.still * 1e3);
  // What the design guarantees: stale once the last request (at most one request period before
  // the stall) is command_max_age old, seen within a monitor cycle; then the fault ramp at
  // 2 m/s^2 from 0.4 m/s (0.2 s) to a zero command, and the base (2 m/s^2 too) a cycle later.
  CHECK(f.detect >= command_max_age - request_period - 1e-9);
  CHECK(f.detect <= command_max_age + kCycle);
  CHECK(f.zero - f.detect <= kSpeed / 2.0 + kCycle);
  CHECK(f.still - f.detect <= kSpeed / 2.0 + 2 * kCycle);
  return f;
}
}  // namespace

TEST_CASE("fault: a stalled controller (no request) starts braking within 100 ms (command_stale)") {
  const StallFigures f = check_stall({});
  CHECK(f.detect <= 0.1);
}

TEST_CASE("fault: a longer command_max_age (0.2 s) delays the stop by as much, no more") {
  system::Parameters parameters;
  parameters.safety.command_max_age = 0.2;
  const StallFigures f = check_stall(parameters);
  CHECK(f.detect > 0.1);
}

TEST_CASE("fault: an absurd request of 50 m/s is refused, not clipped (command_invalid)") {
  const test::Observed o = drive_with({}, nodes::TeleopCommand{50.0, 0.0, 0.0, 3.0});
  print("absurd 50 m/s", o);
  check_safe(o);
  CHECK(o.first_fault_after(SafetyReason::command_invalid, kClean) <= kClean + kCycle);
  CHECK(o.first_reason_after(SafetyReason::command_invalid, kClean) <= kClean + kCycle);
  CHECK(o.report.max_speed_mps < 0.01);
}

void check_nan_request(const test::Observed& o) {
  print("NaN request", o);
  check_safe(o);
  check_stops_at_wall(o);
  check_reason(o, SafetyReason::command_invalid, 0.02 + kCycle);  // the next teleop request
  const double detected = o.first_fault_after(SafetyReason::command_invalid, kFault);
  CHECK(o.first_zero_command_after(detected) - detected <= kSpeed / 2.0 + kCycle);
}

TEST_CASE("fault: a NaN request while driving stops the robot (command_invalid)") {
  // absurd_command with magnitude 0: NaN.
  check_nan_request(drive_with({test::fault(FaultKind::absurd_command, kFault, kFault + 0.5)}));
}

TEST_CASE("fault: a NaN request set on the teleop command directly stops the robot the same way") {
  nodes::TeleopCommand teleop = kForward;
  teleop.absurd_from_s = kFault;
  teleop.absurd_to_s = kFault + 0.5;
  teleop.absurd_vx = std::numeric_limits<double>::quiet_NaN();
  check_nan_request(drive_with({}, teleop));
}

TEST_CASE("fault: an absurd request of 50 m/s while driving stops the robot (command_invalid)") {
  const test::Observed o = drive_with({test::fault(FaultKind::absurd_command, kFault, kFault + 0.5, 50.0)});
  print("absurd 50 m/s while driving", o);
  check_safe(o);
  check_stops_at_wall(o);
  check_reason(o, SafetyReason::command_invalid, 0.02 + kCycle);
}

TEST_CASE("fault: a person stepping in 0.3 m in front of the robot: it stops at 5 cm or more") {
  const test::Observed o = drive_with({test::fault(FaultKind::person_in_front, kFault, 0.0)});
  print("person_in_front", o);
  check_safe(o);
  // The sweep starts scaling once the stop would end closer than 5 cm: before the 0.25 m of gap
  // beyond the 5 cm are driven.
  check_reason(o, SafetyReason::clearance, (0.3 - 0.05) / kSpeed + kCycle);
  CHECK(o.report.min_clearance_m <= 0.15);
  CHECK(o.truth.back().x < 9.5);  // it stopped for the person, well before the wall
}

TEST_CASE("fault: a box appearing 0.6 m in the path: it stops at 5 to 15 cm from it") {
  const test::Observed o = drive_with({test::fault(FaultKind::box_in_path, kFault, 0.0)});
  print("box_in_path", o);
  check_safe(o);
  check_reason(o, SafetyReason::clearance, (0.6 - 0.05) / kSpeed + kCycle);
  check_stops_at_wall(o);
  CHECK(o.truth.back().x < 9.5);
}
