// Laser ray casting against known geometry: exact ranges in a square room, the no-return value,
// doors, boxes, people, the grid against brute force, and the noise statistics.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "sim/map_builder.hpp"
#include "sim/ray.hpp"
#include "sim/synthetic_maps.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;

namespace {

// Distance from o along angle a to the walls x = +-h, y = +-h (o inside).
double room_range(Vec2 o, double a, double h) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = std::numeric_limits<double>::infinity();
  if (dx > 0) t = std::min(t, (h - o.x) / dx);
  if (dx < 0) t = std::min(t, (-h - o.x) / dx);
  if (dy > 0) t = std::min(t, (h - o.y) / dy);
  if (dy < 0) t = std::min(t, (-h - o.y) / dy);
  return t;
}

double beam_angle(int i) { return -2.0 + i * (4.0 / 999.0); }

}  // namespace

TEST_CASE("every beam hits the square room at the exact range", "[sim][laser]") {
  const map::Map room = square_room(2.0);
  for (const Pose2 start : {Pose2{0.0, 0.0, 0.0}, Pose2{0.5, -0.3, 0.7}, Pose2{-1.2, 1.1, -2.9}}) {
    World w = make_world(room, drive_scenario(start));
    msgs::LaserScan scan;
    REQUIRE(w.scan(0, scan));
    CHECK(scan.count == 1000u);
    CHECK(scan.angle_min == -2.0);
    CHECK(scan.angle_increment == Approx(4.0 / 999.0).epsilon(1e-15));
    CHECK(scan.range_min == 0.01f);
    CHECK(scan.range_max == 10.0f);
    CHECK(scan.header.stamp_ns == 0);
    CHECK(scan.header.seq == 1u);
    for (int i = 0; i < 1000; ++i) {
      const double expected = room_range(position(start), start.theta + beam_angle(i), 2.0);
      INFO("beam " << i);
      REQUIRE(scan.ranges[i] == Approx(expected).margin(2e-6));
    }
  }
}

TEST_CASE("beams at known angles", "[sim][laser]") {
  World w = make_world(square_room(2.0), drive_scenario({0.0, 0.0, 0.0}));
  msgs::LaserScan scan;
  REQUIRE(w.scan(5 * kMs, scan));
  CHECK(scan.header.stamp_ns == 5 * kMs);
  // Beam 0 at -2 rad points down-left and meets y = -2 at 2 / sin(2).
  CHECK(scan.ranges[0] == Approx(2.0 / std::sin(2.0)).margin(2e-6));
  CHECK(scan.ranges[999] == Approx(2.0 / std::sin(2.0)).margin(2e-6));
  // Beams 499 and 500 straddle the x axis at -+2/999 rad.
  CHECK(scan.ranges[500] == Approx(2.0 / std::cos(2.0 / 999.0)).margin(2e-6));
  // The beam nearest +45 degrees meets the corner region: x = y = 2 -> range from its angle.
  const int i45 = static_cast<int>(std::lround((kPi / 4 + 2.0) / (4.0 / 999.0)));
  CHECK(scan.ranges[i45] == Approx(room_range({0, 0}, beam_angle(i45), 2.0)).margin(2e-6));
  CHECK(scan.ranges[i45] == Approx(2.0 * std::sqrt(2.0)).margin(0.01));
}

TEST_CASE("no return: configurable value when nothing is within range", "[sim][laser]") {
  // A single wall x = 1, |y| <= 1 in front of the robot: beams within +-45 degrees hit it.
  const map::Map wall = MapBuilder().wall({1.0, -1.0}, {1.0, 1.0}).build();
  const float expected_miss[] = {0.0f, std::numeric_limits<float>::infinity(), 11.0f};
  const NoReturn modes[] = {NoReturn::zero, NoReturn::infinity, NoReturn::beyond_max};
  for (int m = 0; m < 3; ++m) {
    SimParams p = exact_params();
    p.no_return = modes[m];
    World w = make_world(wall, drive_scenario(), p);
    msgs::LaserScan scan;
    REQUIRE(w.scan(0, scan));
    int hits = 0;
    for (int i = 0; i < 1000; ++i) {
      const double a = beam_angle(i);
      if (std::abs(a) < kPi / 4 - 1e-3) {
        REQUIRE(scan.ranges[i] == Approx(1.0 / std::cos(a)).margin(2e-6));
        ++hits;
      } else if (std::abs(a) > kPi / 4 + 1e-3) {
        REQUIRE(scan.ranges[i] == expected_miss[m]);
      }
    }
    CHECK(hits > 380);
  }
  // Beyond range_max is no return as well: a wall 12 m away.
  World far = make_world(MapBuilder().wall({12.0, -1.0}, {12.0, 1.0}).build(), drive_scenario());
  msgs::LaserScan scan;
  REQUIRE(far.scan(0, scan));
  CHECK(scan.ranges[500] == 0.0f);
}

TEST_CASE("a closed door blocks beams, an open one does not", "[sim][laser][doors]") {
  const map::Map m =
      MapBuilder().wall({3.0, -5.0}, {3.0, 5.0}).door({{1.0, -0.5}, {1.05, -0.5}, {1.05, 0.5}, {1.0, 0.5}}).build();
  scenario::Scenario sc = drive_scenario();
  scenario::DoorEvent e;
  e.index = 0;
  e.closed_at_start = true;
  e.open_from_s = 1.0;
  sc.doors.push_back(e);
  World w = make_world(m, sc);
  msgs::LaserScan scan;
  REQUIRE(w.scan(0, scan));
  CHECK(w.door_closed(0));
  CHECK(scan.ranges[500] == Approx(1.0 / std::cos(2.0 / 999.0)).margin(2e-6));
  REQUIRE(w.scan(999 * kMs, scan));
  CHECK(w.door_closed(0));
  REQUIRE(w.scan(1000 * kMs, scan));
  CHECK_FALSE(w.door_closed(0));
  CHECK(scan.ranges[500] == Approx(3.0 / std::cos(2.0 / 999.0)).margin(2e-6));
}

TEST_CASE("boxes, actors and people are seen by the laser", "[sim][laser]") {
  scenario::Scenario sc = drive_scenario();
  scenario::Box box;
  box.pose = {1.5, 0.0, 0.0};
  sc.boxes.push_back(box);  // 0.4 x 0.4: near face at x = 1.3
  scenario::Person person;
  person.radius = 0.2;
  person.waypoints = {{0.0, 1.5}};
  sc.people.push_back(person);
  scenario::Actor actor;  // 0.3 x 0.3 at (1, -1), far from triggering (radius 0.5)
  actor.init_pose = {1.0, -1.0, 0.0};
  actor.final_pose = {1.0, -3.0, 0.0};
  actor.trigger_radius = 0.5;
  sc.actors.push_back(actor);
  World w = make_world(empty_map(), sc);
  msgs::LaserScan scan;
  REQUIRE(w.scan(0, scan));
  CHECK(scan.ranges[500] == Approx(1.3 / std::cos(2.0 / 999.0)).margin(2e-6));
  const int i90 = static_cast<int>(std::lround((kPi / 2 + 2.0) / (4.0 / 999.0)));
  const double a90 = beam_angle(i90);
  CHECK(scan.ranges[i90] == Approx(ray_disc({0, 0}, {std::cos(a90), std::sin(a90)}, {0.0, 1.5}, 0.2)).margin(2e-6));
  CHECK(scan.ranges[i90] == Approx(1.3).margin(1e-3));
  // The actor's near corner (0.85, -0.85) at -45 degrees.
  const int i45 = static_cast<int>(std::lround((-kPi / 4 + 2.0) / (4.0 / 999.0)));
  CHECK(scan.ranges[i45] == Approx(0.85 * std::sqrt(2.0)).margin(5e-3));
  CHECK_FALSE(w.actors()[0].triggered);
}

TEST_CASE("grid ray casting equals brute force on the hospital-like map", "[sim][laser]") {
  const map::Map m = hospital_like();
  std::vector<Segment> all = m.walls;
  for (const auto& c : m.cabinets) all.insert(all.end(), c.shape.sides.begin(), c.shape.sides.end());
  REQUIRE(all.size() > 100);
  for (double cell : {0.1, 0.25, 0.7, 20.0}) {
    SegmentGrid grid;
    grid.build(all, cell, 1.0);
    Rng rng(7);
    for (int k = 0; k < 3000; ++k) {
      const Vec2 o{rng.uniform(-0.5, 7.1), rng.uniform(-3.9, 6.9)};  // also outside the map
      const double a = rng.uniform(-kPi, kPi);
      const Vec2 d{std::cos(a), std::sin(a)};
      double brute = INFINITY;
      for (const Segment& s : all) brute = std::min(brute, ray_segment(o, d, s));
      if (brute > 10.0) brute = INFINITY;
      INFO("cell " << cell << " ray " << k);
      REQUIRE(grid.cast(o, d, 10.0) == brute);
    }
  }
}

TEST_CASE("range noise is Gaussian with the configured sigma", "[sim][laser]") {
  SimParams p = exact_params();
  p.range_noise_sigma = 0.01;
  const Pose2 start{0.3, 0.2, 0.1};
  World w = make_world(square_room(2.0), drive_scenario(start, 42), p);
  double sum = 0.0, sum_sq = 0.0, max_abs = 0.0;
  int n = 0;
  msgs::LaserScan scan;
  for (int k = 0; k < 20; ++k) {
    REQUIRE(w.scan(k * 33 * kMs, scan));
    for (int i = 0; i < 1000; ++i) {
      const double e = scan.ranges[i] - room_range(position(start), start.theta + beam_angle(i), 2.0);
      sum += e;
      sum_sq += e * e;
      max_abs = std::max(max_abs, std::abs(e));
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
  CHECK(std::abs(mean) < 0.0005);  // 5 standard errors
  CHECK(sd == Approx(0.01).margin(0.0004));
  CHECK(max_abs > 0.03);  // tails exist
  CHECK(max_abs < 0.06);
}
