// `picopilot drive` into walls (issue 4's first Done-when): straight, sideways, diagonally into a
// corner and turning next to a wall, each in lockstep and in real time. The referee judges from
// ground truth: no contact, at least 5 cm left, and at most 15 cm when translating (safe, not timid).
// Backwards, where the laser is blind (issue 13): into a wall never seen, and towards a box seen
// before the robot turned away from it.
#include <catch2/catch.hpp>
#include <cstdio>

#include "fault_fixture.hpp"

using namespace pp;

namespace {

struct DriveCase {
  const char* name;
  const char* file;
  nodes::TeleopCommand teleop;
  bool translation;
  bool blind = false;    // backing up: no full speed (the blind-side limit), and only where it has seen
  bool reaches = false;  // blind: it comes within 15 cm all the same (it saw the floor free)
};

nodes::TeleopCommand turn_then_back() {
  nodes::TeleopCommand c{0.0, 0.0, 1.2, 2.7};
  c.next[c.next_count++] = {-0.5, 0.0, 0.0, 8.0};
  return c;
}

void check_drive(const DriveCase& c, system::Clocking clocking) {
  const test::Observed o = test::run_drive(c.file, c.teleop, {}, clocking);
  const referee::Report& r = o.report;
  std::printf("drive %s (%s): collisions %d, min clearance %.4f m, max speed %.3f m/s, max turn %.3f rad/s\n", c.name,
              clocking == system::Clocking::lockstep ? "lockstep" : "real time", r.collisions, r.min_clearance_m,
              r.max_speed_mps, r.max_turn_rps);
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance_m >= 0.05);
  CHECK(r.max_speed_mps <= 0.5);
  CHECK(r.max_turn_rps <= 1.2);
  if (c.blind) {
    CHECK(r.max_speed_mps <= 0.2 * 1.01);  // the referee differentiates true poses
    CHECK(o.saw(msgs::SafetyReason::clearance));
    if (c.reaches) CHECK(r.min_clearance_m <= 0.15);
  } else if (c.translation) {
    CHECK(r.min_clearance_m <= 0.15);
    CHECK(r.max_speed_mps > 0.45);  // it drove at full speed before the stop
    CHECK(o.saw(msgs::SafetyReason::clearance));
  } else {
    CHECK(r.max_turn_rps > 1.0);  // it turned at full rate until the corner came near
    CHECK(o.saw(msgs::SafetyReason::clearance));
  }
}

// Wall 1.5 m from the centre in the direction of motion (drive_rotate: 0.25 m, turning).
const DriveCase kStraight{"straight", "drive_wall.yaml", {0.5, 0.0, 0.0, 4.0}, true};
const DriveCase kSide{"sideways", "drive_side.yaml", {0.0, 0.5, 0.0, 4.0}, true};
const DriveCase kDiagonal{"diagonal", "drive_corner.yaml", {0.35, 0.35, 0.0, 4.0}, true};
const DriveCase kRotate{"rotating", "drive_rotate.yaml", {0.0, 0.0, 1.2, 2.0}, false};
const DriveCase kBackUnseen{"backwards, unseen wall", "drive_back.yaml", {-0.5, 0.0, 0.0, 6.0}, true, true};
const DriveCase kBackBox{
    "backwards, box seen before turning", "drive_back_box.yaml", turn_then_back(), true, true, true};

}  // namespace

TEST_CASE("drive: straight into a wall at 0.5 m/s, lockstep") { check_drive(kStraight, system::Clocking::lockstep); }
TEST_CASE("drive: sideways into a wall at 0.5 m/s, lockstep") { check_drive(kSide, system::Clocking::lockstep); }
TEST_CASE("drive: diagonally into a corner at 0.49 m/s, lockstep") {
  check_drive(kDiagonal, system::Clocking::lockstep);
}
TEST_CASE("drive: turning at 1.2 rad/s next to a wall, lockstep") { check_drive(kRotate, system::Clocking::lockstep); }

TEST_CASE("drive: backwards at 0.5 m/s towards an unseen wall, lockstep") {
  check_drive(kBackUnseen, system::Clocking::lockstep);
}
TEST_CASE("drive: backwards at 0.5 m/s towards a box seen before turning, lockstep") {
  check_drive(kBackBox, system::Clocking::lockstep);
}

TEST_CASE("drive: straight into a wall at 0.5 m/s, real time") { check_drive(kStraight, system::Clocking::realtime); }
TEST_CASE("drive: sideways into a wall at 0.5 m/s, real time") { check_drive(kSide, system::Clocking::realtime); }
TEST_CASE("drive: diagonally into a corner at 0.49 m/s, real time") {
  check_drive(kDiagonal, system::Clocking::realtime);
}
TEST_CASE("drive: turning at 1.2 rad/s next to a wall, real time") { check_drive(kRotate, system::Clocking::realtime); }
TEST_CASE("drive: backwards at 0.5 m/s towards an unseen wall, real time") {
  check_drive(kBackUnseen, system::Clocking::realtime);
}
TEST_CASE("drive: backwards at 0.5 m/s towards a box seen before turning, real time") {
  check_drive(kBackBox, system::Clocking::realtime);
}
