// Room to turn: facing a wall closer than the corners' swing, a turn in place becomes a slow step
// away from the wall within the laser's view; with room, or when the turn is not in place, the
// request is kept; the other way round is taken when only it is clear. Behind the robot, where the
// laser is blind, what the control node stands in for it (the map's walls, remembered returns)
// blocks the turn the same way, and the step is then forward.
#include "control/room_to_turn.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace pp;
using namespace pp::control;

namespace {

// A wall across the robot's axis at x (robot frame: ahead when positive, behind when negative),
// 2 m wide, points every 1 cm.
std::vector<Vec2> wall_across(double x) {
  std::vector<Vec2> w;
  for (double y = -1.0; y <= 1.0 + 1e-9; y += 0.01) w.push_back({x, y});
  return w;
}

ClearMotion clear_of(const std::vector<Vec2>& points) {
  ClearMotion c;
  c.points = points.data();
  c.point_count = static_cast<uint32_t>(points.size());
  return c;
}

}  // namespace

TEST_CASE("room to turn: facing a wall too close to turn, the robot steps away from it, in view") {
  // The body's front is at x = 0.10; the corners swing out to the half-diagonal, 0.224 m.
  const std::vector<Vec2> near = wall_across(0.19);  // 9 cm from the front: turning would touch it
  const ClearMotion clear = clear_of(near);
  REQUIRE_FALSE(clear.rotation_clear(1.0, 0.3));
  REQUIRE_FALSE(clear.rotation_clear(-1.0, 0.3));
  const Twist step = room_to_turn({0.0, 0.0, 0.4}, clear);
  CHECK(step.w == 0.0);
  CHECK(step.vx < 0.0);                                                                     // away from the wall ...
  CHECK(std::fabs(std::atan2(step.vy, step.vx)) <= RoomToTurnConfig{}.blind_angle + 1e-9);  // ... but in view
  CHECK(std::hypot(step.vx, step.vy) == Approx(RoomToTurnConfig{}.step_speed));
  CHECK(clear.straight_clear({step.vx / 0.1, step.vy / 0.1}, RoomToTurnConfig{}.step_check));

  // Far enough: the turn as asked.
  const std::vector<Vec2> far = wall_across(0.40);
  const Twist turn = room_to_turn({0.0, 0.0, 0.4}, clear_of(far));
  CHECK(turn.vx == 0.0);
  CHECK(turn.vy == 0.0);
  CHECK(turn.w == 0.4);
  // Not a turn in place: unchanged, however close the wall.
  const Twist drive = room_to_turn({-0.1, 0.0, 0.0}, clear);
  CHECK(drive.vx == -0.1);
  CHECK(drive.w == 0.0);
}

TEST_CASE("room to turn: the other way round when only it is clear, and the turn kept when nothing is") {
  // A post 7 cm off the left side, near the front: turning left swings the left side's front half
  // towards it, turning right swings it away.
  const std::vector<Vec2> post = {{0.05, 0.27}};
  const ClearMotion clear = clear_of(post);
  REQUIRE_FALSE(clear.rotation_clear(1.0, 0.3));
  REQUIRE(clear.rotation_clear(-1.0, 0.3));
  const Twist t = room_to_turn({0.0, 0.0, 0.4}, clear);
  CHECK(t.w == -0.4);
  CHECK(t.vx == 0.0);

  // Boxed in on every side within 5 cm: no step is clear, the turn is left as asked (the safety
  // monitor refuses it).
  std::vector<Vec2> box;
  for (double s = -0.3; s <= 0.3 + 1e-9; s += 0.01) {
    box.push_back({0.15, s});
    box.push_back({-0.15, s});
    box.push_back({s, 0.25});
    box.push_back({s, -0.25});
  }
  const Twist kept = room_to_turn({0.0, 0.0, 0.4}, clear_of(box));
  CHECK(kept.w == 0.4);
  CHECK(kept.vx == 0.0);
  CHECK(kept.vy == 0.0);
}

TEST_CASE("room to turn: a wall behind, known only from the map or the memory, makes the step forward") {
  // The rear edge is at x = -0.10; a wall 3 cm behind it (as the control node adds it in the blind
  // sector): the rear corners would swing into it either way.
  const std::vector<Vec2> behind = wall_across(-0.13);
  const ClearMotion clear = clear_of(behind);
  REQUIRE_FALSE(clear.rotation_clear(1.0, 0.3));
  REQUIRE_FALSE(clear.rotation_clear(-1.0, 0.3));
  const Twist step = room_to_turn({0.0, 0.0, -0.3}, clear);
  CHECK(step.w == 0.0);
  CHECK(step.vx == Approx(RoomToTurnConfig{}.step_speed));  // straight ahead, away from the wall
  CHECK(std::fabs(step.vy) < 1e-9);
}

TEST_CASE("room to turn: facing a wall with both sides blocked, the step is straight back") {
  // The wall 9 cm from the front (as in the first case) and a post 10 cm off each side: no step in
  // view is clear, so only backing makes room; nothing is known behind (laser points only).
  std::vector<Vec2> pocket = wall_across(0.19);
  pocket.push_back({-0.05, 0.30});
  pocket.push_back({-0.05, -0.30});
  const ClearMotion clear = clear_of(pocket);
  REQUIRE_FALSE(clear.rotation_clear(1.0, 0.3));
  REQUIRE_FALSE(clear.rotation_clear(-1.0, 0.3));
  const Twist step = room_to_turn({0.0, 0.0, 0.4}, clear);
  CHECK(step.w == 0.0);
  CHECK(step.vx == Approx(-RoomToTurnConfig{}.step_speed));
  CHECK(std::fabs(step.vy) < 1e-9);
  // A wall behind as well (the map's or the memory's, with a trusted pose): the turn is kept.
  std::vector<Vec2> boxed = pocket;
  for (const Vec2& p : wall_across(-0.13)) boxed.push_back(p);
  CHECK(room_to_turn({0.0, 0.0, 0.4}, clear_of(boxed)).w == 0.4);
}
