// The escape room end to end in lockstep: the shipped rooms, judged by the referee.
#include <catch2/catch.hpp>

#include "system_fixture.hpp"

using namespace pp;

TEST_CASE("escape room 1 is escaped without collision within 2 minutes") {
  const referee::Report r = test::run_file("escape_1.yaml");
  CHECK(r.success);
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance_m >= 0.05);
  CHECK(r.sim_time_s <= 120.0);
}
