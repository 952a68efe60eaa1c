// The simulator on the shipped maps (maps/*.json via the map loader) and the shipped scenarios:
// every scenario builds a world, random starts are clear, and the laser equals brute force.
#include <catch2/catch.hpp>

#include <string>

#include "map/map.hpp"
#include "scenario/scenario.hpp"
#include "sim/ray.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;

namespace {

const std::string kMaps = std::string(PICOPILOT_SOURCE_DIR) + "/maps";

map::Map load(const std::string& name) {
  auto m = map::load_map(kMaps + "/" + name);
  INFO(m.error());
  REQUIRE(m.ok());
  return *m;
}

}  // namespace

TEST_CASE("hospital.json: random starts are clear and the laser equals brute force", "[sim][maps]") {
  const map::Map m = load("hospital.json");
  REQUIRE(m.start_area.has_value());
  std::vector<Segment> all = map::static_segments(m);
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    scenario::Scenario sc = drive_scenario({}, seed);
    sc.random_start = true;
    World w = make_world(m, sc);
    INFO("seed " << seed);
    CHECK(w.clearance() >= 0.1);
    CHECK_FALSE(w.in_contact());
    msgs::LaserScan scan;
    REQUIRE(w.scan(0, scan));
    const Pose2 p = w.pose();
    for (int i = 0; i < 1000; ++i) {
      const double a = p.theta + scan.angle_min + i * scan.angle_increment;
      const Vec2 d{std::cos(a), std::sin(a)};
      double brute = INFINITY;
      for (const Segment& s : all) brute = std::min(brute, ray_segment(position(p), d, s));
      const float expected = brute <= 10.0 ? static_cast<float>(brute) : 0.0f;
      REQUIRE(scan.ranges[i] == Approx(expected).margin(1e-6));
    }
  }
}

#ifdef PICOPILOT_HAVE_SCENARIO_LOADER
TEST_CASE("every shipped scenario builds a world", "[sim][maps]") {
  for (const char* name : {"hospital_demo.yaml", "escape_1.yaml", "escape_2.yaml", "drive_open.yaml", "drive_wall.yaml"}) {
    INFO(name);
    auto sc = scenario::load_scenario(kMaps + "/scenarios/" + name, kMaps);
    INFO(sc.error());
    REQUIRE(sc.ok());
    const map::Map m = [&] {
      auto mm = map::load_map(sc->map_path);
      INFO(mm.error());
      REQUIRE(mm.ok());
      return *mm;
    }();
    auto w = World::create(m, *sc, SimParams{});
    INFO(w.error());
    REQUIRE(w.ok());
    CHECK(w->clearance() > 0.0);
    w->advance_to(1'000'000'000);
    CHECK_FALSE(w->in_contact());
  }
}
#endif
