// The hospital challenge end to end in lockstep: all 7 cabinets in a shuffled order around 3 boxes,
// 2 moving objects and a door that closes mid-run, for 20 seeds, judged by the referee, which
// also measures the localization error against the truth.
#include <catch2/catch.hpp>

#include <random>
#include <sstream>

#include "app/app_config.hpp"
#include "referee/referee.hpp"
#include "system_fixture.hpp"

using namespace pp;

namespace {

// Fisher-Yates with a plain modulo draw: the same order on every standard library.
std::vector<int> shuffled(std::vector<int> v, uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (std::size_t i = v.size() - 1; i > 0; --i) std::swap(v[i], v[rng() % (i + 1)]);
  return v;
}

// One seed of `file` with the cabinets in `order` (empty: the scenario's own order), checked
// against every bar the challenge and issue 5 set.
void check_hospital_seed(const std::string& file, uint64_t seed, std::vector<int> order,
                         const system::Parameters& parameters = {}) {
  const referee::Report r = test::run_file(file, std::nullopt, parameters, [&](scenario::Scenario& s) {
    s.seed = seed;
    if (order.empty()) order = s.cabinets;
    s.cabinets = order;
  });
  std::ostringstream what;
  what << file << ", seed " << seed << ", order";
  for (int c : order) what << " " << c;
  for (const std::string& f : r.failures) what << "\n  " << f;
  INFO(what.str());
  CHECK(r.success);
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance_m >= 0.05);
  CHECK(r.cabinets_visited == order);
  for (const referee::Visit& v : r.visits) {
    CHECK(v.in_square);
    CHECK(std::fabs(v.heading_err_rad) <= referee::kFacingToleranceRad);
  }
  CHECK(r.longest_idle_s <= 25.0);
  CHECK(r.mission_done_t <= 600.0);
  // Localization against the truth, with the simulator's wheel drift on (issue 5's bar).
  CHECK(r.localization.converged);
  CHECK(r.localization.convergence_time_s <= 5.0);
  CHECK(r.localization.rmse_m <= 0.03);
  CHECK(r.localization.max_err_m <= 0.10);
  CHECK(r.localization.rmse_heading_rad <= kPi / 180.0);
}

// Runs `file` for seeds 1..seeds, each with the cabinets `cabinets` in an order shuffled by the
// seed (none: the scenario's own order).
void check_hospital(const std::string& file, uint64_t seeds, const std::vector<int>& cabinets = {}) {
  for (uint64_t seed = 1; seed <= seeds; ++seed)
    check_hospital_seed(file, seed, cabinets.empty() ? std::vector<int>{} : shuffled(cabinets, seed));
}

}  // namespace

TEST_CASE("hospital: 20 seeds, all 7 cabinets in a shuffled order, boxes, actors, a door shutting on the route") {
  check_hospital("hospital_full.yaml", 20, {0, 1, 2, 3, 4, 5, 6});
}

// Issue 17: the same hospital converted to a map_server grid (0.025 m) and its side file.
TEST_CASE("hospital on the grid map: 20 seeds, all 7 cabinets in a shuffled order, boxes, actors, a door shutting") {
  check_hospital("hospital_grid_full.yaml", 20, {0, 1, 2, 3, 4, 5, 6});
}

// The demo scenario on the grid map over a few seeds: a closed door to route round, one that
// closes during the run, a box, a trolley and a person.
TEST_CASE("hospital demo on the grid map: seeds 1 to 5") { check_hospital("hospital_grid_demo.yaml", 5); }

// Seed 10 of the demo on the grid map: the start-area cloud settled 0.2 m up the hallway from
// the truth, with a fifth of its beams through the side openings; the global restart that
// followed converged at the hallway's far end (rmse 2.885 m, heading rmse 66.5 deg, lost 8.7 s).
// The localizer now refines from poses round a stuck cloud before it restarts globally. With the
// shipped configuration, as `picopilot run maps/scenarios/hospital_grid_demo.yaml --seed 10`.
TEST_CASE("hospital demo on the grid map: seed 10, a start-up cloud beside the truth") {
  const auto config = app::load_app_config(PICOPILOT_SOURCE_DIR "/config/picopilot.yaml");
  REQUIRE(config.ok());
  check_hospital_seed("hospital_grid_demo.yaml", 10, {}, app::system_parameters(*config));
}

// The hand-drawn grid world: curved walls, a pillar and clutter in the image, a box and a person
// besides, all 5 cabinets in a shuffled order.
TEST_CASE("hospital mission on the hand-drawn clinic grid map: 10 seeds") {
  check_hospital("clinic_grid.yaml", 10, {0, 1, 2, 3, 4});
}

// `picopilot run maps/scenarios/hospital_grid_full.yaml --lockstep --seed 9`: the scenario's own
// order (4 0 6 2 5 1 3) with the shipped configuration. Leaving cabinet 6 the robot passed
// 0.35 m from a moving object, random particles injected into the tracked filter took it to the
// hospital's half-turn alias and the track was dropped (lost 5.8 s, rmse 0.80 m, heading rmse
// 24 deg); the tracked filter takes no random particles since. The JSON hospital's seed 4 lost
// its track the same way (3.6 s, rmse 0.64 m, heading rmse 15.6 deg).
TEST_CASE("hospital in the scenario's own order: grid seed 9 and JSON seed 4") {
  const auto config = app::load_app_config(PICOPILOT_SOURCE_DIR "/config/picopilot.yaml");
  REQUIRE(config.ok());
  const system::Parameters parameters = app::system_parameters(*config);
  check_hospital_seed("hospital_grid_full.yaml", 9, {}, parameters);
  check_hospital_seed("hospital_full.yaml", 4, {}, parameters);
}
