// `picopilot drive` into walls (issue 4's first Done-when): straight, sideways, diagonally into a
// corner and turning next to a wall, each in lockstep and in real time. The referee judges from
// ground truth: no contact, at least 5 cm left, and at most 15 cm when translating (safe, not timid).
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
};

void check_drive(const DriveCase& c, system::Clocking clocking) {
  const test::Observed o = test::run_drive(c.file, c.teleop, {}, clocking);
  const referee::Report& r = o.report;
  std::printf("drive %s (%s): collisions %d, min clearance %.4f m, max speed %.3f m/s, max turn %.3f rad/s\n",
              c.name, clocking == system::Clocking::lockstep ? "lockstep" : "real time", r.collisions,
              r.min_clearance_m, r.max_speed_mps, r.max_turn_rps);
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance_m >= 0.05);
  CHECK(r.max_speed_mps <= 0.5);
  CHECK(r.max_turn_rps <= 1.2);
  if (c.translation) {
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

}  // namespace

TEST_CASE("drive: straight into a wall at 0.5 m/s, lockstep") { check_drive(kStraight, system::Clocking::lockstep); }
TEST_CASE("drive: sideways into a wall at 0.5 m/s, lockstep") { check_drive(kSide, system::Clocking::lockstep); }
TEST_CASE("drive: diagonally into a corner at 0.49 m/s, lockstep") { check_drive(kDiagonal, system::Clocking::lockstep); }
TEST_CASE("drive: turning at 1.2 rad/s next to a wall, lockstep") { check_drive(kRotate, system::Clocking::lockstep); }

TEST_CASE("drive: straight into a wall at 0.5 m/s, real time") { check_drive(kStraight, system::Clocking::realtime); }
TEST_CASE("drive: sideways into a wall at 0.5 m/s, real time") { check_drive(kSide, system::Clocking::realtime); }
TEST_CASE("drive: diagonally into a corner at 0.49 m/s, real time") { check_drive(kDiagonal, system::Clocking::realtime); }
TEST_CASE("drive: turning at 1.2 rad/s next to a wall, real time") { check_drive(kRotate, system::Clocking::realtime); }
