// Random start poses (uniform in the start area, clear of everything) and determinism: the same
// scenario and seed give bit-identical sensor data, a different seed does not.
#include <catch2/catch.hpp>
#include <cstring>
#include <set>

#include "sim/synthetic_maps.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;

TEST_CASE("random start: inside the start area, 0.1 m from everything, from the seed", "[sim][start]") {
  const map::Map m = hospital_like();
  std::set<double> xs;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    scenario::Scenario sc = drive_scenario({}, seed);
    sc.random_start = true;
    scenario::Box b;  // a box in the start area, which the start must avoid
    b.pose = {3.55, 0.0, 0.3};
    sc.boxes.push_back(b);
    World w = make_world(m, sc, SimParams{});
    const Pose2 s = w.start_pose();
    INFO("seed " << seed);
    CHECK(s.x >= 3.05);
    CHECK(s.x <= 4.05);
    CHECK(s.y >= -0.5);
    CHECK(s.y <= 0.5);
    CHECK(s.theta > -kPi);
    CHECK(s.theta <= kPi);
    CHECK(w.clearance() >= 0.1);
    CHECK(w.pose().x == s.x);
    xs.insert(s.x);
    World again = make_world(m, sc, SimParams{});
    CHECK(again.start_pose().x == s.x);
    CHECK(again.start_pose().theta == s.theta);
  }
  CHECK(xs.size() == 30u);
}

TEST_CASE("same scenario and seed -> identical scans and odometry", "[sim][determinism]") {
  const map::Map m = hospital_like();
  auto run = [&](uint64_t seed, std::vector<float>* ranges, std::vector<double>* odo) {
    scenario::Scenario sc = drive_scenario({3.55, -0.2, 1.57}, seed);
    scenario::Person q;
    q.waypoints = {{3.3, 2.0}, {3.9, 4.0}};
    sc.people.push_back(q);
    SimParams p;  // defaults: noise, drift, acceleration limits
    p.odom_noise_xy = 0.002;
    World w = make_world(m, sc, p);
    msgs::LaserScan scan;
    msgs::Odometry odom;
    for (int64_t t = 0; t < 10 * kSec; t += 10 * kMs) {
      w.command(0.2, 0.0, 0.05, t);
      if ((t / kMs) % 30 == 0 && w.scan(t, scan)) ranges->insert(ranges->end(), scan.ranges, scan.ranges + scan.count);
      if ((t / kMs) % 30 == 0) {
        w.odometry(t, odom);
        odo->insert(odo->end(), {odom.x, odom.y, odom.theta});
      }
    }
    odo->insert(odo->end(), {w.pose().x, w.pose().y, w.pose().theta});
  };
  std::vector<float> r1, r2, r3;
  std::vector<double> o1, o2, o3;
  run(9, &r1, &o1);
  run(9, &r2, &o2);
  run(10, &r3, &o3);
  REQUIRE(r1.size() == r2.size());
  CHECK(std::memcmp(r1.data(), r2.data(), r1.size() * sizeof(float)) == 0);
  CHECK(std::memcmp(o1.data(), o2.data(), o1.size() * sizeof(double)) == 0);
  REQUIRE(r1.size() == r3.size());
  CHECK(std::memcmp(r1.data(), r3.data(), r1.size() * sizeof(float)) != 0);
  CHECK(o1.back() != o3.back());
}
