// Around a box: the free direction goes straight when nothing is in the way, round a box that is,
// keeps to the side it chose, and never translates toward something within the disc.
#include "mission/free_direction.hpp"

#include <catch2/catch.hpp>

#include "mini_world.hpp"
#include "sensing/scan_interpreter.hpp"

using namespace pp;
using namespace pp::mission;
using namespace pp::mission::test;

namespace {

sensing::ScanPoints scan_from(const Walls& walls, const Pose2& pose) {
  sensing::ScanInterpreter interpreter;
  sensing::ScanPoints points;
  interpreter.interpret(cast_scan(walls, pose, 0.0, 1), points);
  return points;
}

Walls box_at(Vec2 c, double half) {
  const Vec2 p[4] = {
      {c.x + half, c.y + half}, {c.x - half, c.y + half}, {c.x - half, c.y - half}, {c.x + half, c.y - half}};
  return {{p[0], p[1]}, {p[1], p[2]}, {p[2], p[3]}, {p[3], p[0]}};
}

}  // namespace

TEST_CASE("free direction: straight when clear, round a box when not") {
  Walls walls = closed_room(6.0, 6.0);
  const Pose2 pose{1.0, 3.0, 0.0};
  FreeDirection chooser;
  Vec2 dir;
  {
    const sensing::ScanPoints points = scan_from(walls, pose);
    CHECK(chooser.choose(points, {2.0, 0.0}, dir) == Approx(0.8));
    CHECK(dir.x == Approx(1.0));
  }
  const Walls box = box_at({1.8, 3.0}, 0.2);
  walls.insert(walls.end(), box.begin(), box.end());
  const sensing::ScanPoints points = scan_from(walls, pose);
  CHECK(clear_distance(points, {1.0, 0.0}, 0.3, 0.8) < 0.4);
  const double clear = chooser.choose(points, {2.0, 0.0}, dir);
  CHECK(clear == Approx(0.8));
  CHECK(std::fabs(dir.y) > 0.3);  // round it
  CHECK(dir.x > 0.0);             // still on the way
  const double side = dir.y > 0.0 ? 1.0 : -1.0;
  Vec2 again;
  chooser.choose(points, {2.0, 0.0}, again);
  CHECK(again.y * side > 0.0);  // the same side next time
}

TEST_CASE("free direction: toward a wall right in front, it goes along the wall, never at it") {
  const Walls walls = closed_room(4.0, 4.0);
  const Pose2 pose{3.65, 2.0, 0.0};  // 0.35 m from the east wall, facing it
  FreeDirection chooser;
  Vec2 dir;
  const sensing::ScanPoints points = scan_from(walls, pose);
  CHECK(clear_distance(points, {1.0, 0.0}, 0.3, 0.8) == Approx(0.05).margin(0.02));
  CHECK(clear_distance(points, {0.0, 1.0}, 0.3, 0.8) == Approx(0.8));  // along it
  chooser.choose(points, {1.0, 0.0}, dir);
  CHECK(dir.x <= 0.05);  // no closer to the wall than the margin allows
}
