// The escape room with an alcove, two boxes and a corridor with a 90-degree bend (issue 18):
// map::generate_cluttered_room seeds 1-50 in lockstep, judged by the referee, in five parts of ten
// seeds (each part its own ctest, a few seconds each). With the shipped configuration, as
// `picopilot escape --cluttered` runs them (the compiled defaults differ, e.g. the safety monitor's
// min_clearance 0.05 against the shipped 0.06, issue 20).
#include <catch2/catch.hpp>

#include "app/app_config.hpp"
#include "map/cluttered_room.hpp"
#include "system_fixture.hpp"

using namespace pp;

namespace {

void run_seeds(uint64_t first, uint64_t last) {
  const auto config = app::load_app_config(PICOPILOT_SOURCE_DIR "/config/picopilot.yaml");
  REQUIRE(config.ok());
  const system::Parameters parameters = app::system_parameters(*config);
  int escaped = 0;
  for (uint64_t seed = first; seed <= last; ++seed) {
    const map::ClutteredRoom room = map::generate_cluttered_room(seed);
    scenario::Scenario s = scenario::escape_scenario("cluttered", "cluttered", room.finish_line, room.start, seed);
    for (const Pose2& b : room.boxes) s.boxes.push_back({b, map::kBoxSide, map::kBoxSide});
    const referee::Report r = test::run(s, room.map, parameters);
    INFO("cluttered seed " << seed << " (picopilot escape --cluttered --seed " << seed << " --lockstep)");
    CHECK(r.success);
    CHECK(r.collisions == 0);
    CHECK(r.min_clearance_m >= 0.05);
    CHECK(r.mission_done_t <= 120.0);
    CHECK(r.longest_idle_s <= 25.0);
    escaped += (r.success && r.collisions == 0 && r.min_clearance_m >= 0.05 && r.mission_done_t <= 120.0 &&
                r.longest_idle_s <= 25.0)
                   ? 1
                   : 0;
  }
  CHECK(escaped == static_cast<int>(last - first + 1));
}

}  // namespace

TEST_CASE("cluttered escape rooms, seeds 1-10: escaped without collision within 2 minutes") { run_seeds(1, 10); }
TEST_CASE("cluttered escape rooms, seeds 11-20: escaped without collision within 2 minutes") { run_seeds(11, 20); }
TEST_CASE("cluttered escape rooms, seeds 21-30: escaped without collision within 2 minutes") { run_seeds(21, 30); }
TEST_CASE("cluttered escape rooms, seeds 31-40: escaped without collision within 2 minutes") { run_seeds(31, 40); }
TEST_CASE("cluttered escape rooms, seeds 41-50: escaped without collision within 2 minutes") { run_seeds(41, 50); }
