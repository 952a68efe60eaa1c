// Scripted objects: actors (trigger radius, speed, shuttling, pausing), walking people, doors at
// their scripted times, and scenario validation.
#include <catch2/catch.hpp>

#include "sim/map_builder.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;

namespace {

scenario::Actor shuttle(bool repeat) {
  scenario::Actor a;
  a.length = 0.3;
  a.width = 0.3;
  a.velocity = 0.5;
  a.trigger_radius = 1.0002;  // off the substep grid: x > 1.9998 first at t = 4.000 s
  a.repeat = repeat;
  a.init_pose = {3.0, 0.0, 0.3};
  a.final_pose = {3.0, 2.0, 0.0};
  return a;
}

// Drives the robot from (0,0) along +x at 0.5 m/s until x = 2.1 and stops there. The actor
// triggers in the substep ending at 4.000 s (x = 0.5 t > 3 - 1.0002).
constexpr int64_t kTrigger = 4000 * kMs;
void approach_and_stop(World& w) {
  for (int64_t t = 0; t < 4200 * kMs; t += 100 * kMs) {
    w.command(0.5, 0.0, 0.0, t);
    if (t <= 3900 * kMs) REQUIRE_FALSE(w.actors()[0].triggered);
  }
  w.command(0.0, 0.0, 0.0, 4200 * kMs);
}

}  // namespace

TEST_CASE("an actor waits for the robot, then moves at its velocity", "[sim][actors]") {
  SimParams p = exact_params();
  p.actor_pause_margin_m = -1.0;
  scenario::Scenario sc = drive_scenario();
  sc.actors.push_back(shuttle(false));
  World w = make_world(empty_map(), sc, p);
  approach_and_stop(w);
  REQUIRE(w.actors()[0].triggered);
  CHECK(w.actors()[0].triggered_at_ns == kTrigger);
  w.advance_to(kTrigger + 2 * kSec);
  const Rect r = w.actors()[0].rect;
  CHECK(r.pose.x == Approx(3.0).margin(1e-12));
  CHECK(r.pose.y == Approx(1.0).margin(1e-9));
  CHECK(r.pose.theta == 0.3);  // keeps init_pose's heading
  w.advance_to(kTrigger + 4 * kSec);
  CHECK(w.actors()[0].rect.pose.y == Approx(2.0).margin(1e-9));
  w.advance_to(kTrigger + 4 * kSec + 1 * kMs);  // the sum of 8000 steps may fall short by 1e-13
  CHECK(w.actors()[0].finished);
  w.advance_to(20 * kSec);
  CHECK(w.actors()[0].rect.pose.y == Approx(2.0).margin(1e-9));
}

TEST_CASE("an actor with repeat shuttles back and forth", "[sim][actors]") {
  SimParams p = exact_params();
  p.actor_pause_margin_m = -1.0;
  scenario::Scenario sc = drive_scenario();
  sc.actors.push_back(shuttle(true));
  World w = make_world(empty_map(), sc, p);
  approach_and_stop(w);
  const int64_t t0 = kTrigger;
  const double expect[][2] = {{1.0, 0.5}, {4.0, 2.0}, {5.0, 1.5}, {6.0, 1.0}, {8.0, 0.0}, {9.0, 0.5}, {13.0, 1.5}};
  for (const auto& e : expect) {
    w.advance_to(t0 + static_cast<int64_t>(e[0] * 1e9));
    INFO("t = trigger + " << e[0]);
    CHECK(w.actors()[0].rect.pose.y == Approx(e[1]).margin(1e-9));
    CHECK_FALSE(w.actors()[0].finished);
  }
}

TEST_CASE("an actor pauses while the robot is close (original simulator)", "[sim][actors]") {
  scenario::Scenario sc = drive_scenario({3.0, -0.45, 0.0});  // 0.45 m from the actor: triggers
  sc.actors.push_back(shuttle(false));
  SimParams p = exact_params();  // pause margin 0.3 -> pause radius 0.212 + 0.3
  World w = make_world(empty_map(), sc, p);
  w.advance_to(2 * kSec);
  CHECK(w.actors()[0].triggered);
  CHECK(w.actors()[0].paused);
  CHECK(w.actors()[0].rect.pose.y == 0.0);
  p.actor_pause_margin_m = -1.0;
  World v = make_world(empty_map(), sc, p);
  v.advance_to(2 * kSec);
  CHECK(v.actors()[0].rect.pose.y == Approx(0.5 * 1.999).margin(1e-9));  // triggered in the first substep
}

TEST_CASE("a person walks its waypoint loop from start_s", "[sim][people]") {
  scenario::Scenario sc = drive_scenario();
  scenario::Person q;
  q.radius = 0.25;
  q.velocity = 0.5;
  q.start_s = 1.0;
  q.waypoints = {{2.0, 0.0}, {2.0, 2.0}, {4.0, 2.0}};  // loop length 2 + 2 + 2.828
  sc.people.push_back(q);
  World w = make_world(empty_map(), sc);
  const double loop = 4.0 + 2.0 * std::sqrt(2.0);
  const struct {
    double t, x, y;
  } expect[] = {{0.5, 2.0, 0.0},
                {1.0, 2.0, 0.0},
                {3.0, 2.0, 1.0},
                {5.0, 2.0, 2.0},
                {7.0, 3.0, 2.0},
                {9.0, 4.0, 2.0},
                {11.0, 4.0 - 1.0 / std::sqrt(2.0), 2.0 - 1.0 / std::sqrt(2.0)},
                {1.0 + 2.0 * loop, 2.0, 0.0}};
  for (const auto& e : expect) {
    w.advance_to(static_cast<int64_t>(std::llround(e.t * 1e9)));
    INFO("t = " << e.t);
    CHECK(w.people()[0].disc.centre.x == Approx(e.x).margin(1e-9));
    CHECK(w.people()[0].disc.centre.y == Approx(e.y).margin(1e-9));
    CHECK(w.people()[0].disc.radius == 0.25);
  }
}

TEST_CASE("doors open and close at their scripted times", "[sim][doors]") {
  const map::Map m = MapBuilder()
                         .room(-5, -5, 5, 5)
                         .door({{1.0, -0.5}, {1.05, -0.5}, {1.05, 0.5}, {1.0, 0.5}})
                         .door({{-1.0, -0.5}, {-1.05, -0.5}, {-1.05, 0.5}, {-1.0, 0.5}})
                         .door({{0.0, 2.0}, {0.5, 2.0}, {0.5, 2.05}, {0.0, 2.05}})
                         .build();
  scenario::Scenario sc = drive_scenario();
  scenario::DoorEvent a;
  a.index = 0;
  a.closed_from_s = 2.0;
  scenario::DoorEvent b;
  b.index = 1;
  b.closed_at_start = true;
  b.open_from_s = 3.0;
  sc.doors = {a, b};
  World w = make_world(m, sc);
  CHECK(w.door_count() == 3);
  CHECK_FALSE(w.door_closed(0));
  CHECK(w.door_closed(1));
  CHECK_FALSE(w.door_closed(2));  // no event: open
  w.advance_to(1999 * kMs);
  CHECK_FALSE(w.door_closed(0));
  w.advance_to(2000 * kMs);
  CHECK(w.door_closed(0));
  w.advance_to(2999 * kMs);
  CHECK(w.door_closed(1));
  w.advance_to(3000 * kMs);
  CHECK_FALSE(w.door_closed(1));
  CHECK(w.door_closed(0));
  CHECK(w.door_sides(0).size() == 4u);
  // A closed door counts for the clearance.
  CHECK(w.clearance() == Approx(0.9).margin(1e-12));
}

TEST_CASE("invalid scenarios are rejected naming the key", "[sim][validation]") {
  scenario::Scenario sc = drive_scenario();
  scenario::DoorEvent e;
  e.index = 2;
  sc.doors.push_back(e);
  auto r = World::create(empty_map(), sc, exact_params());
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().find("doors[0].index = 2") != std::string::npos);
  scenario::Scenario sp = drive_scenario();
  sp.people.push_back(scenario::Person{});
  auto q = World::create(empty_map(), sp, exact_params());
  REQUIRE_FALSE(q.ok());
  CHECK(q.error().find("people[0].waypoints") != std::string::npos);
  scenario::Scenario rs = drive_scenario();
  rs.random_start = true;
  auto s = World::create(empty_map(), rs, exact_params());
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().find("start_area") != std::string::npos);
  SimParams bad = exact_params();
  bad.beams = 2000;
  CHECK_FALSE(World::create(empty_map(), drive_scenario(), bad).ok());
}
