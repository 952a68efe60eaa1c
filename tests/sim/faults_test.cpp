// Faults the world injects: laser dropout, frozen scan, bad ranges, odometry jump, wheel slip, a
// person stepping in front, a box appearing in the path. Windows are [from_s, to_s], inclusive.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <iterator>

#include "sim/synthetic_maps.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;
using scenario::FaultKind;

namespace {

scenario::Scenario with_fault(FaultKind kind, double from_s, double to_s, double magnitude = 0.0) {
  scenario::Scenario sc = drive_scenario({0.3, -0.2, 0.4});
  scenario::Fault f;
  f.kind = kind;
  f.from_s = from_s;
  f.to_s = to_s;
  f.magnitude = magnitude;
  sc.faults.push_back(f);
  return sc;
}

}  // namespace

TEST_CASE("laser_dropout: scan() reports nothing new inside the window", "[sim][faults]") {
  World w = make_world(square_room(2.0), with_fault(FaultKind::laser_dropout, 1.0, 2.0));
  msgs::LaserScan scan;
  CHECK(w.scan(900 * kMs, scan));
  CHECK(scan.header.seq == 1u);
  scan.header.seq = 77;
  CHECK_FALSE(w.scan(1000 * kMs, scan));
  CHECK_FALSE(w.scan(1500 * kMs, scan));
  CHECK_FALSE(w.scan(2000 * kMs, scan));
  CHECK(scan.header.seq == 77u);  // untouched
  CHECK(w.scan(2001 * kMs, scan));
  CHECK(scan.header.seq == 2u);
  CHECK(scan.header.stamp_ns == 2001 * kMs);
}

TEST_CASE("frozen_scan: same ranges, new stamps", "[sim][faults]") {
  SimParams p = exact_params();
  p.range_noise_sigma = 0.01;  // even the noise is frozen
  World w = make_world(square_room(2.0), with_fault(FaultKind::frozen_scan, 1.0, 2.0), p);
  msgs::LaserScan before, during, after;
  REQUIRE(w.scan(900 * kMs, before));
  for (int64_t t = 900 * kMs; t <= 1500 * kMs; t += 100 * kMs) w.command(0.3, 0.0, 0.5, t);
  REQUIRE(w.scan(1500 * kMs, during));
  for (int64_t t = 1600 * kMs; t <= 2100 * kMs; t += 100 * kMs) w.command(0.3, 0.0, 0.5, t);
  CHECK(during.header.stamp_ns == 1500 * kMs);
  CHECK(during.header.seq == 2u);
  CHECK(std::equal(std::begin(before.ranges), std::end(before.ranges), std::begin(during.ranges)));
  REQUIRE(w.scan(2100 * kMs, after));
  CHECK_FALSE(std::equal(std::begin(before.ranges), std::end(before.ranges), std::begin(after.ranges)));
}

TEST_CASE("bad_ranges: the given fraction of beams is NaN, inf or 0", "[sim][faults]") {
  for (double fraction : {0.25, 0.0, 1.0, 0.001}) {
    World w = make_world(square_room(2.0), with_fault(FaultKind::bad_ranges, 1.0, 2.0, fraction));
    msgs::LaserScan scan;
    REQUIRE(w.scan(1200 * kMs, scan));
    int nan = 0, inf = 0, zero = 0;
    for (int i = 0; i < 1000; ++i) {
      if (std::isnan(scan.ranges[i]))
        ++nan;
      else if (std::isinf(scan.ranges[i]))
        ++inf;
      else if (scan.ranges[i] == 0.0f)
        ++zero;
      else
        REQUIRE(scan.ranges[i] > 1.0f);  // every beam of the room hits a wall > 1 m away
    }
    const int expected = (fraction <= 0.0 || fraction >= 1.0) ? 1000 : static_cast<int>(std::lround(fraction * 1000));
    INFO("fraction " << fraction);
    CHECK(nan + inf + zero == expected);
    CHECK(nan == (expected + 2) / 3);
    CHECK(inf == (expected + 1) / 3);
    REQUIRE(w.scan(2100 * kMs, scan));
    for (int i = 0; i < 1000; ++i) REQUIRE(scan.ranges[i] > 1.0f);
  }
}

TEST_CASE("odom_jump: odometry jumps once by the magnitude", "[sim][faults]") {
  World w = make_world(square_room(2.0), with_fault(FaultKind::odom_jump, 1.0, 1.5, 0.5));
  msgs::Odometry odom;
  w.odometry(999 * kMs, odom);
  CHECK(odom.x == 0.0);
  w.odometry(1000 * kMs, odom);
  CHECK(odom.x == Approx(0.5).margin(1e-12));  // along the odometry heading (0 here)
  CHECK(odom.y == Approx(0.0).margin(1e-12));
  w.odometry(3000 * kMs, odom);
  CHECK(odom.x == Approx(0.5).margin(1e-12));
  CHECK(w.pose().x == 0.3);  // the truth did not move
}

TEST_CASE("wheel_slip: the truth moves less while odometry reports the command", "[sim][faults]") {
  World w = make_world(empty_map(), with_fault(FaultKind::wheel_slip, 1.0, 2.0, 0.5));
  for (int64_t t = 0; t < 3000 * kMs; t += 100 * kMs) w.command(0.2, 0.0, 0.0, t);
  w.advance_to(3000 * kMs);
  msgs::Odometry odom;
  w.odometry(3000 * kMs, odom);
  CHECK(odom.x == Approx(0.6).margin(1e-9));
  // Slipping in the 1001 substeps starting at 1.000 .. 2.000 s.
  const double moved = 0.2 * 3.0 - 0.1 * 1.001;
  const Pose2 rel = compose(inverse(w.start_pose()), w.pose());
  CHECK(rel.x == Approx(moved).margin(1e-9));
  CHECK(rel.y == Approx(0.0).margin(1e-12));
}

TEST_CASE("person_in_front: a person 0.3 m in front of the footprint for the window", "[sim][faults]") {
  scenario::Scenario sc = with_fault(FaultKind::person_in_front, 1.0, 3.0);
  sc.start = {0.0, 0.0, 0.0};
  World w = make_world(empty_map(), sc);
  REQUIRE(w.people().size() == 1u);
  CHECK_FALSE(w.people()[0].present);
  w.advance_to(999 * kMs);
  CHECK_FALSE(w.people()[0].present);
  CHECK(std::isinf(w.clearance()));
  w.advance_to(1000 * kMs);
  REQUIRE(w.people()[0].present);
  CHECK(w.people()[0].injected);
  CHECK(w.people()[0].disc.centre.x == Approx(0.1 + 0.3 + 0.2).margin(1e-12));
  CHECK(w.clearance() == Approx(0.3).margin(1e-12));
  CHECK(w.nearest().kind == ObstacleKind::person);
  msgs::LaserScan scan;
  REQUIRE(w.scan(1100 * kMs, scan));
  CHECK(scan.ranges[500] == Approx(0.4).margin(1e-4));
  w.advance_to(3000 * kMs);
  CHECK(w.people()[0].present);
  w.advance_to(3001 * kMs);
  CHECK_FALSE(w.people()[0].present);
}

TEST_CASE("box_in_path: a 0.4 m box 0.6 m ahead along the direction of travel", "[sim][faults]") {
  scenario::Scenario sc = with_fault(FaultKind::box_in_path, 1.0, 100.0);
  sc.start = {0.0, 0.0, 0.0};
  World w = make_world(empty_map(), sc);
  for (int64_t t = 0; t <= 1000 * kMs; t += 100 * kMs) w.command(0.0, 0.3, 0.0, t);  // sideways
  w.advance_to(1000 * kMs);
  REQUIRE(w.boxes().size() == 1u);
  const BoxState& b = w.boxes()[0];
  REQUIRE(b.present);
  CHECK(b.injected);
  // Travel along +y: the footprint's edge that way is 0.2 from the centre.
  CHECK(b.rect.pose.x == Approx(0.0).margin(1e-12));
  CHECK(b.rect.pose.y == Approx(w.pose().y + 0.2 + 0.6 + 0.2).margin(1e-12));
  CHECK(b.rect.length == 0.4);
  CHECK(w.clearance() == Approx(0.6).margin(1e-9));
}
