// Scan memory and blind-sector points: what the laser saw stays known behind the robot, what it
// now sees past is forgotten, occluded or faulty beams erase nothing, and old points fade.
#include "sensing/scan_memory.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "sensing/blind_points.hpp"

using namespace pp;
using namespace pp::sensing;

namespace {

// A scan whose beams all return `range`, except those listed as overrides.
msgs::LaserScan scan_of(float range) {
  msgs::LaserScan s;
  s.angle_min = -2.0;
  s.angle_increment = 4.0 / 999.0;
  s.range_min = 0.01f;
  s.range_max = 10.0f;
  s.count = 1000;
  for (uint32_t i = 0; i < s.count; ++i) s.ranges[i] = range;
  return s;
}

int beam_at(double bearing) { return static_cast<int>(std::lround((bearing + 2.0) / (4.0 / 999.0))); }

bool remembers_near(const ScanMemory& m, Vec2 p, double r) {
  for (uint32_t i = 0; i < m.size(); ++i) {
    if (norm(m.points()[i] - p) <= r) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("scan memory: a box seen ahead is still known once behind, deduplicated", "[control][memory]") {
  ScanMemory mem;
  msgs::LaserScan s = scan_of(0.0f);                                 // nothing seen ...
  for (int k = -3; k <= 3; ++k) s.ranges[beam_at(k * 0.01)] = 1.0f;  // ... but a box 1 m ahead
  mem.update({0.0, 0.0, 0.0}, s, 0.0);
  const uint32_t n = mem.size();
  CHECK(n >= 2);
  CHECK(n <= 7);
  CHECK(remembers_near(mem, {1.0, 0.0}, 0.02));
  mem.update({0.0, 0.0, 0.0}, s, 0.1);  // the same returns again: no duplicates
  CHECK(mem.size() == n);
  // The robot drove past and turned around: the box is behind it, out of view; it is remembered and
  // shows up in the blind sector.
  const Pose2 past{1.5, 0.0, 0.0};
  mem.update(past, scan_of(0.0f), 1.0);
  CHECK(remembers_near(mem, {1.0, 0.0}, 0.02));
  Vec2 out[64];
  uint32_t count = 0;
  const uint32_t added = mem.append_blind(past, BlindSector{}, out, &count, 64);
  CHECK(added == n);
  CHECK(count == n);
  CHECK(out[0].x == Approx(-0.5).margin(0.02));
}

TEST_CASE("scan memory: a beam reaching past a point erases it, a nearer return or NaN does not", "[control][memory]") {
  ScanMemory mem;
  msgs::LaserScan s = scan_of(0.0f);
  s.ranges[beam_at(0.0)] = 1.0f;
  mem.update({0.0, 0.0, 0.0}, s, 0.0);
  REQUIRE(remembers_near(mem, {1.0, 0.0}, 0.02));
  // Occluded: something nearer at that bearing. Kept.
  msgs::LaserScan near = scan_of(0.5f);
  mem.update({0.0, 0.0, 0.0}, near, 1.0);
  CHECK(remembers_near(mem, {1.0, 0.0}, 0.02));
  // Faulty beams (NaN): kept.
  msgs::LaserScan bad = scan_of(NAN);
  mem.update({0.0, 0.0, 0.0}, bad, 2.0);
  CHECK(remembers_near(mem, {1.0, 0.0}, 0.02));
  // The person walked away: the beams now reach 3 m. Gone.
  mem.update({0.0, 0.0, 0.0}, scan_of(3.0f), 3.0);
  CHECK_FALSE(remembers_near(mem, {1.0, 0.0}, 0.02));
  // "No return" (0, the original simulator's nothing) also passes it.
  mem.clear();
  mem.update({0.0, 0.0, 0.0}, s, 4.0);
  REQUIRE(remembers_near(mem, {1.0, 0.0}, 0.02));
  mem.update({0.0, 0.0, 0.0}, scan_of(0.0f), 5.0);
  CHECK_FALSE(remembers_near(mem, {1.0, 0.0}, 0.02));
}

TEST_CASE("scan memory: points out of view fade after max_age_s and beyond radius", "[control][memory]") {
  ScanMemoryConfig cfg;
  cfg.max_age_s = 10.0;
  cfg.radius = 3.0;
  ScanMemory mem(cfg);
  msgs::LaserScan s = scan_of(0.0f);
  s.ranges[beam_at(0.0)] = 1.0f;
  mem.update({0.0, 0.0, 0.0}, s, 0.0);
  const Pose2 turned{0.0, 0.0, kPi};  // facing away: the point is behind
  mem.update(turned, scan_of(0.0f), 9.9);
  CHECK(remembers_near(mem, {1.0, 0.0}, 0.02));
  mem.update(turned, scan_of(0.0f), 10.1);
  CHECK(mem.size() == 0);
  mem.update({0.0, 0.0, 0.0}, s, 20.0);
  mem.update({-2.5, 0.0, kPi}, scan_of(0.0f), 21.0);  // 3.5 m away
  CHECK(mem.size() == 0);
}

namespace {

// A wall 2 m ahead across the whole view, with a person (returns at `person_range` around bearing 0)
// in front of it, or none at person_range 0.
msgs::LaserScan wall_and_person(float person_range) {
  msgs::LaserScan s = scan_of(0.0f);
  for (uint32_t i = 0; i < s.count; ++i) {
    const double bearing = s.angle_min + i * s.angle_increment;
    if (std::fabs(bearing) < 0.6) s.ranges[i] = static_cast<float>(2.0 / std::cos(bearing));
  }
  if (person_range > 0.0f) {
    for (int k = -10; k <= 10; ++k) s.ranges[beam_at(k * 0.01)] = person_range;
  }
  return s;
}

}  // namespace

TEST_CASE("scan memory: a person who walked in where the laser saw through fades after moving_max_age_s",
          "[control][memory]") {
  ScanMemory mem;  // moving returns: 2 s, reference scans 0.5 s apart
  const Pose2 here{0.0, 0.0, 0.0};
  // The way is clear for a second: only the wall, 2 m ahead, is seen (and taken as the reference).
  for (int k = 0; k <= 10; ++k) mem.update(here, wall_and_person(0.0f), 0.1 * k);
  CHECK(mem.moving() == 0);
  // A person steps in 1 m ahead, where the beams reached the wall: moving returns.
  mem.update(here, wall_and_person(1.0f), 1.1);
  REQUIRE(remembers_near(mem, {1.0, 0.0}, 0.02));
  CHECK(mem.moving() >= 2);
  // The robot turns away: the wall and the person are behind it. The person is forgotten after
  // moving_max_age_s, the wall (never seen through) is kept.
  const Pose2 turned{0.0, 0.0, kPi};
  mem.update(turned, scan_of(0.0f), 3.0);
  CHECK(remembers_near(mem, {1.0, 0.0}, 0.02));
  mem.update(turned, scan_of(0.0f), 3.2);
  CHECK_FALSE(remembers_near(mem, {1.0, 0.0}, 0.05));
  CHECK(remembers_near(mem, {2.0, 0.0}, 0.02));
  CHECK(mem.moving() == 0);
}

TEST_CASE("scan memory: a person who stands still in view is kept like a wall; moving returns can be off",
          "[control][memory]") {
  ScanMemory mem;  // moving returns: 2 s, reference scans 0.5 s apart
  const Pose2 here{0.0, 0.0, 0.0};
  for (int k = 0; k <= 10; ++k) mem.update(here, wall_and_person(0.0f), 0.1 * k);
  // The person walks in, then stands: after both references have seen them there, their returns
  // are no longer moving, and they stay when the robot turns away.
  for (int k = 0; k <= 20; ++k) mem.update(here, wall_and_person(1.0f), 1.1 + 0.1 * k);
  CHECK(mem.moving() == 0);
  mem.update({0.0, 0.0, kPi}, scan_of(0.0f), 10.0);
  CHECK(remembers_near(mem, {1.0, 0.0}, 0.02));
  // With moving_max_age_s not below max_age_s nothing is moving.
  ScanMemoryConfig off;
  off.moving_max_age_s = off.max_age_s;
  ScanMemory plain(off);
  for (int k = 0; k <= 10; ++k) plain.update(here, wall_and_person(0.0f), 0.1 * k);
  plain.update(here, wall_and_person(1.0f), 1.1);
  CHECK(plain.moving() == 0);
  plain.update({0.0, 0.0, kPi}, scan_of(0.0f), 10.0);
  CHECK(remembers_near(plain, {1.0, 0.0}, 0.02));
}

TEST_CASE("blind points: map segments sampled exactly, only behind the robot and within the radius",
          "[control][memory]") {
  // A wall 0.3 m behind the robot (x = -0.3) and one 0.3 m ahead (x = 0.3).
  const Segment walls[2] = {{{-0.3, -2.0}, {-0.3, 2.0}}, {{0.3, -2.0}, {0.3, 2.0}}};
  Vec2 out[512];
  uint32_t count = 0;
  BlindSector sector;  // 0.8 m, |bearing| > 1.9 rad, 1 cm spacing
  const uint32_t n = append_blind_points({0.0, 0.0, 0.0}, sector, walls, 2, nullptr, 0, out, &count, 512);
  REQUIRE(n > 20);
  double min_x = 1e9, max_x = -1e9;
  for (uint32_t i = 0; i < n; ++i) {
    min_x = std::min(min_x, out[i].x);
    max_x = std::max(max_x, out[i].x);
    CHECK(std::fabs(std::atan2(out[i].y, out[i].x)) > 1.9);
    CHECK(norm(out[i]) <= 0.8 + 1e-9);
  }
  CHECK(min_x == Approx(-0.3));
  CHECK(max_x == Approx(-0.3));  // nothing from the wall ahead
  // The sector's bearing limit: |y| <= 0.3 * tan(pi - 1.9) = 0.3 * 0.3416 ... points with
  // |atan2(y, -0.3)| > 1.9 have |y| < 0.3 * tan(pi - 1.9) = 0.3 * 0.3416 = 0.1025.
  for (uint32_t i = 0; i < n; ++i) CHECK(std::fabs(out[i].y) < 0.3 * std::tan(kPi - 1.9) + 1e-9);
  // Turned around, the other wall is behind.
  count = 0;
  append_blind_points({0.0, 0.0, kPi}, sector, walls, 2, nullptr, 0, out, &count, 512);
  REQUIRE(count > 0);
  CHECK(out[0].x == Approx(-0.3));  // (0.3, y) in the map is 0.3 behind
}
