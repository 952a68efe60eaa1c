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

// Issue 17: the simulator casts into the converted grid's cells (their outline). On the hospital,
// whose faces are multiples of 0.025 m, the grid world must look and feel exactly like the JSON one:
// the same noisy scan (same seed, same noise draws) and the same clearance, doors closed or not.
TEST_CASE("hospital_grid.yaml: the laser and the clearance equal the JSON hospital's", "[sim][maps][grid]") {
  const map::Map json = load("hospital.json");
  auto grid = map::load_map(kMaps + "/hospital_grid.yaml", kMaps + "/hospital_grid.side.yaml");
  INFO(grid.error());
  REQUIRE(grid.ok());
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    scenario::Scenario sc = drive_scenario({}, seed);
    sc.random_start = true;
    sc.doors.push_back({1, std::nullopt, std::nullopt, true, std::nullopt});  // one door closed
    World a = make_world(json, sc, SimParams{});
    World b = make_world(*grid, sc, SimParams{});
    INFO("seed " << seed);
    REQUIRE(a.pose().x == b.pose().x);
    REQUIRE(a.pose().theta == b.pose().theta);
    msgs::LaserScan sa, sb;
    REQUIRE(a.scan(0, sa));
    REQUIRE(b.scan(0, sb));
    int hits = 0;
    for (int i = 0; i < 1000; ++i) {
      REQUIRE(sb.ranges[i] == Approx(sa.ranges[i]).margin(1e-5));
      hits += sa.ranges[i] > 0.0f;
    }
    CHECK(hits > 900);
    CHECK(b.clearance() == Approx(a.clearance()).margin(1e-9));
    // And off the start: a pose in the hallway, one in front of cabinet 6, one beside a door.
    for (const Pose2 p : {Pose2{3.25, 1.5, 0.3}, Pose2{5.9, 2.8, 0.0}, Pose2{2.75, 0.15, 1.2}})
      CHECK(b.clearance_at(p) == Approx(a.clearance_at(p)).margin(1e-9));
  }
}

#ifdef PICOPILOT_HAVE_SCENARIO_LOADER
TEST_CASE("every shipped scenario builds a world", "[sim][maps]") {
  for (const char* name : {"hospital_demo.yaml", "escape_1.yaml", "escape_2.yaml", "drive_open.yaml", "drive_wall.yaml",
                           "hospital_grid_demo.yaml", "clinic_grid.yaml"}) {
    INFO(name);
    auto sc = scenario::load_scenario(kMaps + "/scenarios/" + name, kMaps);
    INFO(sc.error());
    REQUIRE(sc.ok());
    const map::Map m = [&] {
      auto mm = map::load_map(sc->map_path, sc->map_side_path);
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
