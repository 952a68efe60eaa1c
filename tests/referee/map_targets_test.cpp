// The referee's visit geometry agrees with the map module's: every cabinet's target pose in the
// shipped hospital map is an accepted visit, and in_square matches map::in_visit_square.
#include <catch2/catch.hpp>

#include "map/map.hpp"
#include "referee/referee.hpp"
#include "referee/report_json.hpp"
#include "sim/rng.hpp"

using namespace pp;

TEST_CASE("hospital.json: each cabinet's target is an accepted visit", "[referee][maps]") {
  auto m = map::load_map(std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json");
  INFO(m.error());
  REQUIRE(m.ok());
  REQUIRE(m->cabinets.size() == 7u);
  scenario::Scenario s;
  s.mission = scenario::Mission::hospital;
  s.cabinets = {0, 1, 2, 3, 4, 5, 6};
  referee::Referee r(*m, s);
  for (int k = 0; k < 7; ++k) {
    const map::Cabinet& c = m->cabinets[static_cast<size_t>(k)];
    CHECK(referee::in_square(c, position(c.target)));
    CHECK(referee::facing_error(c, c.target) == Approx(0.0).margin(1e-12));
    r.observe(k * 1'000'000'000LL, c.target, 0.3, 0.0, 0.0, 0.2, false);
    r.announce(k * 1'000'000'000LL, k, c.target, "I arrived at cabinet " + std::to_string(k));
  }
  const referee::Report rep = r.report();
  INFO(referee::summary(rep));
  CHECK(rep.success);
  // Points all around each square: the two definitions agree everywhere.
  sim::Rng rng(3);
  for (const map::Cabinet& c : m->cabinets) {
    for (int i = 0; i < 2000; ++i) {
      const Vec2 p{c.front_mid.x + rng.uniform(-0.8, 0.8), c.front_mid.y + rng.uniform(-0.8, 0.8)};
      REQUIRE(referee::in_square(c, p) == map::in_visit_square(c, p));
    }
  }
}
