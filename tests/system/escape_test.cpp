// The escape room end to end in lockstep: the shipped rooms, judged by the referee.
#include <catch2/catch.hpp>

#include "map/escape_generator.hpp"
#include "system_fixture.hpp"

using namespace pp;

TEST_CASE("escape room 1 is escaped without collision within 2 minutes") {
  const referee::Report r = test::run_file("escape_1.yaml");
  CHECK(r.success);
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance_m >= 0.05);
  CHECK(r.sim_time_s <= 120.0);
}

TEST_CASE("20 generated escape rooms are all escaped without collision within 2 minutes") {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const map::GeneratedRoom room = map::generate_escape_room(seed);
    const scenario::Scenario s =
        scenario::escape_scenario("generated", "generated", room.finish_line, room.start, seed);
    const referee::Report r = test::run(s, room.map);
    INFO("seed " << seed);
    CHECK(r.success);
    CHECK(r.collisions == 0);
    CHECK(r.min_clearance_m >= 0.05);
    CHECK(r.mission_done_t <= 120.0);
    CHECK(r.longest_idle_s < 25.0);
  }
}
