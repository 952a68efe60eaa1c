// The monitor's parts on their own: beam-to-point conversion, frozen-scan detection, the odometry history
// (interpolation, jump test) and the deadline-miss window.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/robot.hpp"
#include "safety/frozen_scan.hpp"
#include "safety/miss_window.hpp"
#include "safety/odometry_history.hpp"
#include "safety/scan_points.hpp"

using namespace pp;
using namespace pp::safety;
using Catch::Matchers::WithinAbs;

namespace {

msgs::LaserScan four_beams() {
  msgs::LaserScan s;
  s.angle_min = -kPi / 2;
  s.angle_increment = kPi / 2;  // -90, 0, 90, 180 degrees
  s.range_min = 0.01f;
  s.range_max = 10.0f;
  s.count = 4;
  s.ranges[0] = 1.0f;
  s.ranges[1] = 0.5f;
  s.ranges[2] = 2.0f;
  s.ranges[3] = 0.25f;
  return s;
}

}  // namespace

TEST_CASE("scan points: valid beams become robot-frame points", "[safety][parts]") {
  ScanPoints pts;
  msgs::LaserScan s = four_beams();
  s.header.stamp_ns = 77;
  ScanSummary sum = pts.convert(s, Footprint{}, 0.02);
  REQUIRE(sum.well_formed);
  CHECK(sum.beams == 4);
  CHECK(sum.valid == 4);
  REQUIRE(pts.size() == 4);
  CHECK(pts.stamp_ns() == 77);
  CHECK_THAT(pts.data()[0].x, WithinAbs(0.0, 1e-7));
  CHECK_THAT(pts.data()[0].y, WithinAbs(-1.0, 1e-7));
  CHECK_THAT(pts.data()[1].x, WithinAbs(0.5, 1e-7));
  CHECK_THAT(pts.data()[2].y, WithinAbs(2.0, 1e-7));
  CHECK_THAT(pts.data()[3].x, WithinAbs(-0.25, 1e-7));
  // No return (below range_min, above range_max, NaN, inf) and returns from inside the robot are dropped;
  // a return just inside the edge (contact, noise) is kept.
  s.ranges[0] = 0.005f;
  s.ranges[1] = 11.0f;
  s.ranges[2] = std::numeric_limits<float>::quiet_NaN();
  s.ranges[3] = std::numeric_limits<float>::infinity();
  sum = pts.convert(s, Footprint{}, 0.02);
  CHECK(sum.valid == 0);
  CHECK(pts.size() == 0);
  s = four_beams();
  s.ranges[1] = 0.05f;   // 5 cm inside the front edge: the robot itself
  s.ranges[3] = 0.095f;  // 5 mm inside the rear edge: kept
  sum = pts.convert(s, Footprint{}, 0.02);
  CHECK(sum.valid == 3);
  CHECK_THAT(pts.data()[2].x, WithinAbs(-0.095, 1e-7));
  // Malformed scans.
  s = four_beams();
  s.count = msgs::LaserScan::kMaxBeams + 1;
  CHECK_FALSE(pts.convert(s, Footprint{}, 0.02).well_formed);
  s = four_beams();
  s.angle_increment = std::nan("");
  CHECK_FALSE(pts.convert(s, Footprint{}, 0.02).well_formed);
  s = four_beams();
  s.range_max = s.range_min;
  CHECK_FALSE(pts.convert(s, Footprint{}, 0.02).well_formed);
  // The beam direction cache follows a change of angles.
  s = four_beams();
  s.angle_min = 0.0;
  pts.convert(s, Footprint{}, 0.02);
  CHECK_THAT(pts.data()[0].x, WithinAbs(1.0, 1e-7));
}

TEST_CASE("frozen scan: counts exact repeats only", "[safety][parts]") {
  FrozenScanDetector f;
  msgs::LaserScan s = four_beams();
  CHECK(f.update(s) == 0);
  CHECK(f.update(s) == 1);
  CHECK(f.update(s) == 2);
  s.ranges[2] = std::nextafter(s.ranges[2], 3.0f);  // the smallest change breaks the run
  CHECK(f.update(s) == 0);
  CHECK(f.update(s) == 1);
  s.count = 3;
  CHECK(f.update(s) == 0);
}

TEST_CASE("odometry history: interpolates poses between samples", "[safety][parts]") {
  OdometryHistory h;
  Pose2 p;
  CHECK_FALSE(h.pose_at(0, p));
  h.push(100, {0.0, 0.0, 3.0});
  h.push(200, {1.0, 2.0, -3.0});  // heading crosses +-pi: the short way round
  h.push(150, {9.0, 9.0, 0.0});   // older than the latest: ignored
  REQUIRE(h.pose_at(150, p));
  CHECK_THAT(p.x, WithinAbs(0.5, 1e-12));
  CHECK_THAT(p.y, WithinAbs(1.0, 1e-12));
  CHECK_THAT(std::fabs(p.theta), WithinAbs(kPi, 1e-9));
  REQUIRE(h.pose_at(100, p));
  CHECK(p.x == 0.0);
  REQUIRE(h.pose_at(200, p));
  CHECK(p.x == 1.0);
  CHECK_FALSE(h.pose_at(99, p));
  CHECK_FALSE(h.pose_at(201, p));
  CHECK(h.latest_stamp() == 200);
  // A full ring keeps the newest kCapacity samples.
  for (int i = 0; i < 40; ++i) h.push(300 + i * 10, {static_cast<double>(i), 0.0, 0.0});
  CHECK_FALSE(h.pose_at(200, p));
  REQUIRE(h.pose_at(300 + 39 * 10 - 5, p));
  CHECK_THAT(p.x, WithinAbs(38.5, 1e-12));
  h.clear();
  CHECK(h.empty());
}

TEST_CASE("odometry jump: judged against what a base can do in the time between samples", "[safety][parts]") {
  const OdometryJumpLimits lim{1.0, 0.02, 3.0, 0.1};
  const int64_t period = 33'333'333;
  CHECK_FALSE(is_odometry_jump({0, 0, 0}, 0, {0.05, 0.0, 0.0}, period, lim));  // 0.053 allowed
  CHECK(is_odometry_jump({0, 0, 0}, 0, {0.06, 0.0, 0.0}, period, lim));
  CHECK_FALSE(is_odometry_jump({0, 0, 0}, 0, {0.0, 0.0, 0.19}, period, lim));  // 0.2 rad allowed
  CHECK(is_odometry_jump({0, 0, 0}, 0, {0.0, 0.0, 0.21}, period, lim));
  CHECK_FALSE(is_odometry_jump({0, 0, 3.1}, 0, {0.0, 0.0, -3.1}, period, lim));       // across +-pi: 0.08 rad
  CHECK(is_odometry_jump({0, 0, 0}, 0, {1.05, 0.0, 0.0}, 1'000'000'000, lim));        // 1.02 m allowed in 1 s
  CHECK_FALSE(is_odometry_jump({0, 0, 0}, 0, {1.05, 0.0, 0.0}, 1'100'000'000, lim));  // after a longer gap
  CHECK(is_odometry_jump({0, 0, 0}, 0, {std::nan(""), 0.0, 0.0}, period, lim));
}

TEST_CASE("deadline-miss window: new misses within a sliding window", "[safety][parts]") {
  MissWindow w;
  const int64_t s = 1'000'000'000;
  w.update(0, 50);  // the first total is only a baseline
  CHECK(w.misses_within(0, s) == 0);
  w.update(s / 10, 52);
  w.update(2 * s / 10, 53);
  CHECK(w.misses_within(3 * s / 10, s) == 3);
  CHECK(w.misses_within(s + s / 10, s) == 1);  // the first increment has left the window
  CHECK(w.misses_within(s + 2 * s / 10, s) == 0);
  w.update(s + 3 * s / 10, 10);  // the thread restarted: new baseline, no misses
  CHECK(w.misses_within(s + 3 * s / 10, s) == 0);
  w.update(s + 4 * s / 10, 11);
  CHECK(w.misses_within(s + 4 * s / 10, s) == 1);
  // More increments than the ring holds: the sum stays at least the ring's size.
  MissWindow m;
  m.update(0, 0);
  for (int i = 1; i <= 100; ++i) m.update(i, static_cast<uint64_t>(i));
  CHECK(m.misses_within(100, s) == MissWindow::kCapacity);
}
