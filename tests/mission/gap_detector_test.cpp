// Exit (gap) detection on synthetic scans: rooms of several sizes, corridors 0.5/1.0/1.5 m wide
// on every wall at several bearings, corner-flush exits, noise, and scans with no exit in view.
#include "mission/gap_detector.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "mini_world.hpp"
#include "sensing/scan_interpreter.hpp"

using namespace pp;
using namespace pp::mission;
using namespace pp::mission::test;

namespace {

bool detect(const Walls& walls, const Pose2& pose, Gap& gap, double noise = 0.0) {
  static sensing::ScanInterpreter interpreter;
  static sensing::ScanPoints points;
  static GapDetector detector;
  interpreter.reset();
  interpreter.interpret(cast_scan(walls, pose, noise, 7), points);
  return detector.find_exit(points, gap);
}

double wall_length(const Room& r) { return (r.side == Side::east || r.side == Side::west) ? r.h : r.w; }

}  // namespace

TEST_CASE("gap: corridors of 0.5, 1.0 and 1.5 m on every wall, seen at several bearings") {
  const double sizes[3][2] = {{3.0, 3.0}, {4.0, 5.0}, {6.0, 4.0}};
  const double widths[3] = {0.5, 1.0, 1.5};
  const Side sides[4] = {Side::east, Side::north, Side::west, Side::south};
  const double bearings[3] = {0.0, 1.0, -1.2};  // where the exit appears, robot frame
  int cases = 0;
  for (const auto& sz : sizes)
    for (double width : widths)
      for (Side side : sides)
        for (double bearing : bearings) {
          Room probe = make_room(sz[0], sz[1], side, 0.0, width);
          const double offset = 0.4 * (wall_length(probe) - width);
          const Room room = make_room(sz[0], sz[1], side, offset, width);
          const Vec2 centre{0.5 * room.w, 0.5 * room.h};
          const Vec2 to_exit = room.entrance_mid - centre;
          const Pose2 pose{centre.x, centre.y, std::atan2(to_exit.y, to_exit.x) - bearing};
          INFO("room " << sz[0] << "x" << sz[1] << " width " << width << " side " << int(side) << " bearing "
                       << bearing);
          Gap gap;
          REQUIRE(detect(room.walls, pose, gap));
          CHECK(gap.width == Approx(width).margin(0.04));
          const Vec2 mid = transform(pose, gap.mid);
          CHECK(norm(mid - room.entrance_mid) < 0.04);
          const Vec2 dir = rotate(gap.direction, pose.theta);
          CHECK(std::fabs(std::atan2(cross(room.direction, dir), dot(room.direction, dir))) < 0.05);
          // a is left of the direction of travel.
          CHECK(cross(gap.direction, gap.a - gap.mid) > 0.0);
          ++cases;
        }
  CHECK(cases == 108);
}

TEST_CASE("gap: the exit behind the robot is not seen (needs a turn)") {
  for (double width : {0.5, 1.0, 1.5}) {
    const Room room = make_room(4.0, 4.0, Side::east, 1.2, width);
    const Pose2 pose{2.0, 2.0, kPi};  // facing the west wall; the exit is straight behind
    Gap gap;
    CHECK_FALSE(detect(room.walls, pose, gap));
  }
}

TEST_CASE("gap: a closed room has no exit from anywhere") {
  const Walls walls = closed_room(5.0, 3.5);
  const Pose2 poses[] = {{2.5, 1.75, 0.0}, {0.6, 0.6, 0.8}, {4.3, 2.9, -2.5}, {1.0, 3.0, -1.57}};
  for (const Pose2& p : poses) {
    Gap gap;
    CHECK_FALSE(detect(walls, p, gap));
  }
}

TEST_CASE("gap: a corridor flush with a room corner") {
  for (double width : {0.5, 1.0, 1.5}) {
    for (bool at_top : {false, true}) {
      const double offset = at_top ? 4.0 - width : 0.0;
      const Room room = make_room(5.0, 4.0, Side::east, offset, width);
      const Pose2 pose{2.0, 2.0, 0.3};
      INFO("width " << width << (at_top ? " at the top corner" : " at the bottom corner"));
      Gap gap;
      REQUIRE(detect(room.walls, pose, gap));
      CHECK(gap.width == Approx(width).margin(0.04));
      CHECK(norm(transform(pose, gap.mid) - room.entrance_mid) < 0.04);
    }
  }
}

TEST_CASE("gap: oblique view from near a corner, and with +-1 cm range noise") {
  const Room room = make_room(5.0, 4.0, Side::east, 2.6, 0.5);
  const Pose2 pose{0.6, 0.5, 0.2};
  Gap gap;
  REQUIRE(detect(room.walls, pose, gap, 0.01));
  CHECK(gap.width == Approx(0.5).margin(0.05));
  CHECK(norm(transform(pose, gap.mid) - room.entrance_mid) < 0.05);
  CHECK(gap.depth > 1.0);
}

TEST_CASE("gap: openings outside 0.4-1.8 m are not exits") {
  for (double width : {0.3, 2.2}) {
    const Room room = make_room(5.0, 5.0, Side::east, 1.0, width);
    Gap gap;
    INFO("width " << width);
    CHECK_FALSE(detect(room.walls, Pose2{2.5, 2.5, 0.0}, gap));
  }
}

TEST_CASE("gap: an object in front of the wall is not an opening") {
  // A box in front of a closed wall hides part of it: the two visible pieces are collinear with a
  // break, but the beams in between stop short of the wall line.
  Walls walls = closed_room(5.0, 4.0);
  walls.push_back({{4.2, 1.5}, {4.2, 2.3}});
  walls.push_back({{4.2, 2.3}, {4.0, 2.3}});
  walls.push_back({{4.2, 1.5}, {4.0, 1.5}});
  Gap gap;
  CHECK_FALSE(detect(walls, Pose2{1.5, 2.0, 0.0}, gap));
}

TEST_CASE("gap: a short wall piece between a corner and the exit is wall, not a wider opening") {
  // Generated room seed 62: the exit starts 0.59 m from the corner. The corner-flush search must
  // not report corner-to-far-edge (1.51 m) as the opening.
  const Room room = make_room(3.47, 3.28, Side::west, 0.59, 0.92);
  for (const Pose2& pose : {Pose2{2.63, 1.08, 1.97}, Pose2{2.0, 2.0, 3.0}, Pose2{1.2, 0.9, 2.5}}) {
    static sensing::ScanInterpreter interpreter;
    static sensing::ScanPoints points;
    GapDetector detector;
    interpreter.reset();
    interpreter.interpret(cast_scan(room.walls, pose, 0.01, 3), points);
    Gap gap;
    REQUIRE(detector.find_exit(points, gap));
    CHECK(gap.width == Approx(0.92).margin(0.04));
    for (int i = 0; i < detector.gap_count(); ++i) CHECK(detector.gap(i).width < 1.0);
  }
}
