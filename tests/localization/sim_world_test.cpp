// Cross-check on the project's simulator (pp::sim::World, written independently of this folder's
// ray caster): the hospital map with a random start in the start area, 2% wheel-factor drift
// (ten times the original simulator's), 1 cm-class range noise, a box, a person and a closed
// door, driven along the route through doors 1 and 8. Figures against the simulator's truth.
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include "localization/localizer.hpp"
#include "scenario/scenario.hpp"
#include "sim/world.hpp"
#include "sim_fixture.hpp"

using namespace pp;

namespace {
const char* kScenario = R"(map: hospital.json
mission: hospital
cabinets: [1]
start: random
seed: 4
boxes:
  - {x: 3.8, y: 5.2, theta: 0.0, length: 0.4, width: 0.3}
people:
  - {radius: 0.2, velocity: 0.4, start_s: 5.0, waypoints: [[3.75, 4.6], [3.75, 6.1]]}
doors:
  - {index: 0, closed_at_start: true}
  - {index: 5, closed_at_start: true}
)";
const std::vector<Vec2> kRoute = {{3.25, -1.5}, {3.25, 0.15}, {2.9, 0.15}, {1.4, 0.15}, {2.9, 0.15},
                                  {3.25, 0.15}, {3.25, 3.85}, {3.6, 3.85}, {4.9, 3.85}, {3.6, 3.85},
                                  {3.25, 3.85}, {3.25, 6.0},  {3.25, -2.5}};
}  // namespace

TEST_CASE("sim world: hospital route with 2% odometry drift, a box, a person and closed doors") {
  const std::string maps = std::string(PICOPILOT_SOURCE_DIR) + "/maps";
  const auto sc = scenario::parse_scenario(kScenario, "test_sim_world", maps, maps);
  REQUIRE(sc.ok());
  const auto m = map::load_map(sc->map_path);
  REQUIRE(m.ok());
  sim::SimParams sp;
  sp.wheel_factor_max = 0.02;
  auto world = sim::World::create(*m, *sc, sp);
  REQUIRE(world.ok());
  localization::Localizer loc(*m, localization::LocalizationParams{});

  msgs::Odometry odom;
  msgs::LaserScan scan;
  size_t wp = 0;
  int converged_at = -1, dishonest = 0, k = 0;
  double sum_xy = 0.0, sum_t = 0.0, max_xy = 0.0;
  int n = 0;
  const int64_t period = 33333333;
  for (; k < 30 * 300 && wp < kRoute.size(); ++k) {
    const int64_t t = k * period;
    const Pose2 truth = world->pose();
    loctest::Twist tw;
    if (k < 150) {
      tw.w = 0.6;
    } else {
      if (norm(kRoute[wp] - position(truth)) < 0.08) ++wp;
      if (wp >= kRoute.size()) break;
      tw = loctest::go_to(truth, kRoute[wp], 0.45);
    }
    world->command(tw.vx, tw.vy, tw.w, t);
    world->odometry(t, odom);
    loc.on_odometry(odom);
    if (world->scan(t, scan)) loc.on_scan(scan);
    const localization::Estimate e = loc.estimate();
    const Pose2 now = world->pose();
    const double exy = std::hypot(e.pose.x - now.x, e.pose.y - now.y);
    const double et = std::fabs(wrap_angle(e.pose.theta - now.theta));
    if (e.converged && converged_at < 0) converged_at = k;
    if (e.converged && exy >= 0.15) ++dishonest;
    if (converged_at >= 0) {
      sum_xy += exy * exy;
      sum_t += et * et;
      max_xy = std::max(max_xy, exy);
      ++n;
    }
  }
  const double rmse_xy = std::sqrt(sum_xy / std::max(1, n)), rmse_t = std::sqrt(sum_t / std::max(1, n));
  std::printf(
      "[sim world] start (%.2f, %.2f, %.2f), %d steps, converged after %d scans: rmse_xy=%.4f m "
      "rmse_theta=%.3f deg max_xy=%.4f m\n",
      world->start_pose().x, world->start_pose().y, world->start_pose().theta, k, converged_at, rmse_xy,
      rmse_t * 180.0 / kPi, max_xy);
  CHECK(wp == kRoute.size());
  REQUIRE(converged_at >= 0);
  CHECK(converged_at < 150);
  CHECK(dishonest == 0);
  CHECK(rmse_xy <= 0.03);
  CHECK(rmse_t <= 1.0 * kPi / 180.0);
  CHECK(max_xy <= 0.10);
}
