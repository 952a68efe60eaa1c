// The blind side: the laser sees +-2 rad, so behind the robot the monitor goes by memory. It must not
// back into a wall it never saw (it refuses space it has not seen), keep clear of a box it saw before it
// turned away, and still back up freely where it has looked. Also the seen-space grid alone.
#include <catch2/catch.hpp>
#include <cmath>

#include "safety/seen_space.hpp"
#include "safety_test_world.hpp"

using namespace pp;
using namespace pp::safety;
using namespace pp::safety::test;

namespace {

msgs::LaserScan full_scan(float range) {
  msgs::LaserScan s;
  msgs::set_pico_geometry(s);
  for (uint32_t i = 0; i < s.count; ++i) s.ranges[i] = range;
  return s;
}

// The four sides of a box centred at c, half sizes hx, hy (axis-aligned).
std::vector<Segment> box(Vec2 c, double hx, double hy) {
  const Vec2 a{c.x - hx, c.y - hy}, b{c.x + hx, c.y - hy}, d{c.x + hx, c.y + hy}, e{c.x - hx, c.y + hy};
  return {{a, b}, {b, d}, {d, e}, {e, a}};
}

}  // namespace

TEST_CASE("seen space: beams mark up to their return, nothing behind the robot or past a wall", "[safety][blind]") {
  SeenSpace space;
  space.mark_scan({0.0, 0.0, 0.0}, full_scan(1.0f));
  CHECK(space.seen({0.5, 0.0}));
  CHECK(space.seen({0.99, 0.0}));        // the return's own cell
  CHECK(space.seen({0.3, 0.6}));         // 63 degrees left
  CHECK_FALSE(space.seen({1.1, 0.0}));   // past the wall
  CHECK_FALSE(space.seen({-0.5, 0.0}));  // behind: the laser sees +-2 rad
  CHECK_FALSE(space.seen({-0.3, -0.1}));

  // No gaps between beams: every cell within the ray radius of the field of view is marked.
  SeenSpace open;
  open.mark_scan({0.0, 0.0, 0.0}, full_scan(0.0f));  // no return anywhere: open space
  int unseen = 0;
  for (double r = 0.05; r < 1.45; r += 0.01) {
    for (double a = -1.95; a < 1.95; a += 0.01) unseen += open.seen({r * std::cos(a), r * std::sin(a)}) ? 0 : 1;
  }
  CHECK(unseen == 0);
  CHECK_FALSE(open.seen({1.6, 0.0}));  // beyond the ray radius

  // NaN beams say nothing.
  msgs::LaserScan nan_scan = full_scan(std::numeric_limits<float>::quiet_NaN());
  SeenSpace blank;
  blank.mark_scan({0.0, 0.0, 0.0}, nan_scan);
  CHECK_FALSE(blank.seen({0.5, 0.0}));
}

TEST_CASE("seen space: the body, unseen cells behind, and forgetting far cells", "[safety][blind]") {
  SeenSpace space;
  const Footprint fp;
  space.mark_footprint(fp, {1.0, 1.0, 0.0});
  CHECK(space.seen({1.05, 1.15}));
  CHECK_FALSE(space.seen({1.2, 1.0}));
  space.mark_scan({0.0, 0.0, 0.0}, full_scan(1.0f));

  // Unseen cells: only beyond the bearing, within the radius, in the robot's frame.
  Vec2 out[4096];
  uint32_t n = 0;
  space.append_unseen({0.0, 0.0, 0.0}, 0.5, 2.0, out, &n, 4096);
  REQUIRE(n > 0);
  for (uint32_t i = 0; i < n; ++i) {
    CHECK(norm(out[i]) <= 0.5);
    CHECK(std::fabs(std::atan2(out[i].y, out[i].x)) > 2.0);
  }
  // Once the body has been behind, that part is seen.
  space.mark_footprint(fp, {-0.3, 0.0, 0.0});
  uint32_t m = 0;
  space.append_unseen({0.0, 0.0, 0.0}, 0.5, 2.0, out, &m, 4096);
  CHECK(m < n);
  CHECK(m > 0);

  // The window is toroidal: a cell 3.84 m away takes the slot, the near one is forgotten.
  REQUIRE(space.seen({0.5, 0.0}));
  space.mark_footprint(fp, {0.5 + 3.84, 0.0, 0.0});
  CHECK_FALSE(space.seen({0.5, 0.0}));
  CHECK(space.seen({0.5 + 3.84, 0.0}));
}

TEST_CASE("backing into a wall it never saw, at any requested speed: refused, clear of it", "[safety][blind]") {
  // The wall behind is 6 cm to 1.5 m from the rear edge; the robot starts facing away from it and has
  // never looked back: it does not back up at all.
  for (double gap : {0.06, 0.2, 0.6, 1.5}) {
    for (double speed : {0.05, 0.2, 0.5}) {
      World w;
      w.walls = room(-0.1 - gap, -3.0, 3.0, 3.0);
      w.run(0.3);
      w.request = {-speed, 0.0, 0.0};
      w.run(3.0);
      INFO("gap " << gap << " m, speed " << speed << " m/s");
      CHECK(w.min_clearance >= 0.05);
      CHECK(w.pose.x > -0.005);
      CHECK(w.speed() == 0.0);
      CHECK(w.status.reason == msgs::SafetyReason::clearance);
    }
  }
}

TEST_CASE("backing and turning blind: the unseen side is refused for every motion", "[safety][blind]") {
  // Backing while turning, and sliding diagonally backwards, into a corner behind the robot.
  for (const Twist& request : {Twist{-0.3, 0.0, 0.8}, Twist{-0.3, 0.3, 0.0}, Twist{-0.3, -0.3, -1.2}}) {
    World w;
    w.walls = room(-0.5, -0.5, 3.0, 0.5);
    w.run(0.3);
    w.request = request;
    w.run(5.0);
    INFO("request " << request.vx << ", " << request.vy << ", " << request.w);
    CHECK(w.min_clearance >= 0.05);
  }
}

TEST_CASE("a box seen before turning away is remembered behind the robot", "[safety][blind]") {
  // A box 0.5 m ahead; the robot turns round (the box goes behind it), then backs up towards it. The
  // floor between was seen on the way, so it may back up, but it stops short of the box it cannot see.
  World w;
  w.walls = room(-3.0, -3.0, 3.0, 3.0);
  const auto b = box({0.8, 0.0}, 0.2, 0.2);
  w.walls.insert(w.walls.end(), b.begin(), b.end());
  w.run(0.3);
  w.request = {0.0, 0.0, 1.2};
  w.run(M_PI / 1.2 + 0.1);
  w.request = {};
  w.run(0.5);
  REQUIRE(std::fabs(wrap_angle(w.pose.theta - M_PI)) < 0.3);
  w.request = {-0.5, 0.0, 0.0};
  w.run(6.0);
  CHECK(w.min_clearance >= 0.05);
  CHECK(w.true_clearance() <= 0.15);  // backed up to the box: the floor was seen free
  CHECK(w.pose.x > 0.3);
  CHECK(w.max_speed_seen == Approx(0.2));  // the blind-side speed limit still holds
}

TEST_CASE("after an odometry jump the memory stays with the world", "[safety][blind]") {
  // Seen: the floor behind the robot (it turned round first). Then odometry jumps by 1 m; the box the
  // robot saw behind it must still be where it is, not 1 m off.
  World w;
  w.walls = room(-3.0, -3.0, 3.0, 3.0);
  const auto b = box({-0.7, 0.0}, 0.2, 0.2);
  w.walls.insert(w.walls.end(), b.begin(), b.end());
  w.pose.theta = M_PI;  // facing the box
  w.run(0.3);
  w.request = {0.0, 0.0, 1.2};
  w.run(M_PI / 1.2 + 0.1);
  w.request = {};
  w.run(0.3);
  REQUIRE(std::fabs(wrap_angle(w.pose.theta)) < 0.3);
  w.odometry_offset = {1.0, 0.0, 0.0};
  w.run(1.0);  // the jump fault holds the robot still for a while
  w.request = {-0.5, 0.0, 0.0};
  w.run(6.0);
  CHECK(w.min_clearance >= 0.05);
  CHECK(w.true_clearance() <= 0.15);
}
