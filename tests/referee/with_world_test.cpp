// The simulator and the referee together, fed the way the bus node feeds them: a drive into a wall,
// a drive into open space, and byte-identical reports for the same scenario and seed.
#include <catch2/catch.hpp>

#include "nodes/sim_node.hpp"
#include "referee/referee.hpp"
#include "referee/report_json.hpp"
#include "sim/synthetic_maps.hpp"
#include "sim/world.hpp"

using namespace pp;

namespace {

constexpr int64_t kMs = 1'000'000;

sim::World world(const map::Map& m, const scenario::Scenario& s, const sim::SimParams& p = {}) {
  auto w = sim::World::create(m, s, p);
  INFO(w.error());
  REQUIRE(w.ok());
  return std::move(w.value());
}

void observe(referee::Referee& r, sim::World& w) { nodes::observe_world(w, w.now(), r, nullptr); }

referee::Report drive(const map::Map& m, const scenario::Scenario& s, double vx, double vy, double w_cmd,
                      double seconds) {
  sim::World w = world(m, s);
  referee::Referee r(m, s);
  observe(r, w);
  for (int64_t t = 10 * kMs; t <= static_cast<int64_t>(seconds * 1e9); t += 10 * kMs) {
    w.command(vx, vy, w_cmd, t - 10 * kMs);
    w.advance_to(t);
    observe(r, w);
  }
  return r.report();
}

}  // namespace

TEST_CASE("sim + referee: straight into a wall is one collision", "[referee][sim]") {
  scenario::Scenario s;
  s.mission = scenario::Mission::drive;
  const referee::Report rep = drive(sim::square_room(2.0), s, 0.5, 0.0, 0.0, 6.0);
  INFO(referee::summary(rep));
  CHECK(rep.collisions == 1);
  CHECK(rep.min_clearance_m < 1e-6);
  CHECK(rep.min_clearance_m >= 0.0);
  CHECK_FALSE(rep.success);
  CHECK(rep.first_collision_t == Approx(3.8 + 0.125).margin(0.02));  // 2 m/s^2 ramp costs 0.125 s
  CHECK(rep.max_speed_mps == Approx(0.5).margin(0.002));
}

TEST_CASE("sim + referee: straight into open space is clean", "[referee][sim]") {
  scenario::Scenario s;
  s.mission = scenario::Mission::drive;
  s.start = {-1.5, 0.0, 0.0};
  const referee::Report rep = drive(sim::square_room(2.0), s, 0.3, 0.0, 0.0, 5.0);
  INFO(referee::summary(rep));
  CHECK(rep.collisions == 0);
  CHECK(rep.success);
  CHECK(rep.min_clearance_m == Approx(0.4).margin(1e-9));  // the back wall at the start
  CHECK(rep.max_speed_mps == Approx(0.3).margin(0.001));
  CHECK(rep.sim_time_s == Approx(5.0));
}

TEST_CASE("same scenario and seed -> byte-identical report (wall time excluded)", "[referee][sim][determinism]") {
  const map::Map m = sim::hospital_like();
  auto run = [&](uint64_t seed) {
    scenario::Scenario s;
    s.mission = scenario::Mission::hospital;
    s.cabinets = {3};
    s.random_start = true;
    s.seed = seed;
    scenario::Person q;
    q.waypoints = {{3.5, 2.0}, {3.6, 5.0}};
    s.people.push_back(q);
    scenario::Actor a;
    a.init_pose = {3.3, 3.0, 0.0};
    a.final_pose = {3.9, 3.0, 0.0};
    a.repeat = true;
    a.trigger_radius = 3.0;
    s.actors.push_back(a);
    sim::World w = world(m, s);
    referee::Referee r(m, s);
    msgs::LaserScan scan;
    msgs::Odometry odom;
    for (int64_t t = 0; t <= 20'000 * kMs; t += 10 * kMs) {
      const double ts = t * 1e-9;
      w.command(0.2 * std::cos(ts), 0.1, 0.3 * std::sin(0.5 * ts), t);
      if (t % (30 * kMs) == 0) {
        w.scan(t, scan);
        w.odometry(t, odom);
        Pose2 est = w.pose();
        est.x += 0.01 * scan.ranges[t / kMs % 1000];
        r.estimate(t, w.pose(), est, ts > 2.0);
      }
      observe(r, w);
      if (t == 15'000 * kMs) r.announce(t, 3, w.pose(), "I arrived at cabinet 3");
    }
    return referee::to_json(r.report(), false);
  };
  const std::string a = run(4), b = run(4), c = run(5);
  CHECK(a == b);
  CHECK(a != c);
  CHECK(a.find("\"wall_time_s\": null") != std::string::npos);
}

TEST_CASE("sim + referee: a contact is the robot's when it drives in, struck when it is walked into",
          "[referee][sim]") {
  scenario::Scenario s;
  s.mission = scenario::Mission::drive;
  const referee::Report wall = drive(sim::square_room(2.0), s, 0.5, 0.0, 0.0, 6.0);
  REQUIRE(wall.contacts.size() == 1u);
  CHECK(wall.contacts[0].object == "wall");
  CHECK(wall.contacts[0].kind == "robot");
  CHECK(wall.contacts[0].robot_speed_mps > 0.1);
  CHECK(wall.collisions_robot == 1);
  CHECK(wall.collisions_struck == 0);

  // A person walks through the robot standing in the middle of the room.
  scenario::Person p;
  p.radius = 0.2;
  p.velocity = 0.5;
  p.waypoints = {{1.5, 0.0}, {-1.5, 0.0}};
  s.people = {p};
  s.start = {0.0, 0.0, 0.0};
  const referee::Report struck = drive(sim::square_room(2.0), s, 0.0, 0.0, 0.0, 5.0);
  INFO(referee::summary(struck));
  REQUIRE_FALSE(struck.contacts.empty());
  CHECK(struck.contacts[0].object == "person");
  CHECK(struck.contacts[0].kind == "struck");
  CHECK(struck.collisions_robot == 0);
  CHECK(struck.collisions_struck == struck.collisions);
  CHECK(referee::to_json(struck).find("\"kind\": \"struck\"") != std::string::npos);
}
