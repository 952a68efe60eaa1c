// `picopilot drive` end to end in lockstep: a constant request through control/cmd -> safety ->
// simulated base, judged by the referee from ground truth.
#include <catch2/catch.hpp>

#include "system_fixture.hpp"

using namespace pp;

TEST_CASE("drive into open space moves at full speed without collision") {
  const referee::Report r = test::run_file("drive_open.yaml", nodes::TeleopCommand{0.5, 0.0, 0.0, 4.0});
  CHECK(r.success);
  CHECK(r.collisions == 0);
  CHECK(r.max_speed_mps <= 0.5);
  CHECK(r.max_speed_mps > 0.45);
}

TEST_CASE("drive straight into a wall at 0.5 m/s stops between 5 and 15 cm from it") {
  const referee::Report r = test::run_file("drive_wall.yaml", nodes::TeleopCommand{0.5, 0.0, 0.0, 6.0});
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance_m >= 0.05);
  CHECK(r.min_clearance_m <= 0.15);
  CHECK(r.max_speed_mps > 0.45);
}
