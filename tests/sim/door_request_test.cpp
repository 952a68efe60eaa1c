// The door bell (World::request_open_door, emc::IO::sendOpendoorRequest): which robot positions
// count as "in front of" a closed door, and that a door opened this way stays open.
#include <catch2/catch.hpp>

#include "sim/map_builder.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;

namespace {

// Door 0: 1.0 m wide along y (y -0.5..0.5), 5 cm thick (x 1.0..1.05), closed at the start and,
// by its schedule, closed again from 3 s. Door 1 far away along +y, closed at the start.
World door_world() {
  const map::Map m = MapBuilder()
                         .room(-5, -5, 5, 5)
                         .door({{1.0, -0.5}, {1.05, -0.5}, {1.05, 0.5}, {1.0, 0.5}})
                         .door({{0.0, 3.0}, {0.9, 3.0}, {0.9, 3.2}, {0.0, 3.2}})
                         .build();
  scenario::Scenario sc = drive_scenario();
  scenario::DoorEvent a;
  a.index = 0;
  a.closed_at_start = true;
  a.open_from_s = 2.0;
  a.closed_from_s = 3.0;
  scenario::DoorEvent b;
  b.index = 1;
  b.closed_at_start = true;
  sc.doors = {a, b};
  return make_world(m, sc);
}

}  // namespace

TEST_CASE("door request: only a robot in front of a closed door opens it", "[sim][doors]") {
  World w = door_world();
  REQUIRE(w.door_closed(0));
  REQUIRE(w.door_closed(1));
  // The door's centre line is x = 1.025; the reach is 1.0 m across it, the width 0.5 m either side.
  CHECK_FALSE(w.request_open_door({0.02, 0.0, 0.0}));  // 1.005 m away: too far
  CHECK_FALSE(w.request_open_door({0.5, 0.51, 0.0}));  // beside the doorway
  CHECK_FALSE(w.request_open_door({0.5, -0.51, 0.0}));
  CHECK(w.door_closed(0));
  CHECK(w.request_open_door({0.03, 0.5, 1.0}));  // 0.995 m away, at the edge: any heading
  CHECK_FALSE(w.door_closed(0));
  CHECK(w.door_closed(1));                             // the other door is not in front
  CHECK_FALSE(w.request_open_door({0.03, 0.5, 1.0}));  // nothing closed there any more
}

TEST_CASE("door request: from the far side, and the door stays open", "[sim][doors]") {
  World w = door_world();
  CHECK(w.request_open_door({2.0, 0.0, kPi}));  // 0.975 m beyond the door
  CHECK_FALSE(w.door_closed(0));
  // The schedule would close the door again from 3 s; a door opened on request stays open.
  w.advance_to(5 * kSec);
  CHECK_FALSE(w.door_closed(0));
  CHECK(w.door_closed(1));
  // Door 1 (0.9 m wide along x, centre line y = 3.1) opens from inside its reach.
  CHECK_FALSE(w.request_open_door({0.45, 2.09, 0.0}));
  CHECK(w.request_open_door({0.45, 2.11, 0.0}));
  CHECK_FALSE(w.door_closed(1));
}

TEST_CASE("a door set to close on approach shuts once the robot comes within reach, for good", "[sim][doors]") {
  const map::Map m = MapBuilder().room(-5, -5, 5, 5).door({{2.0, -0.5}, {2.05, -0.5}, {2.05, 0.5}, {2.0, 0.5}}).build();
  scenario::Scenario sc = drive_scenario();
  scenario::DoorEvent e;
  e.index = 0;
  e.close_within_m = 1.0;
  sc.doors = {e};
  World w = make_world(m, sc);
  REQUIRE_FALSE(w.door_closed(0));
  // Drive towards the door at 0.5 m/s: its centre (2.025, 0) is 1 m away once x = 1.025.
  for (int64_t t = 0; t <= 2'600'000'000; t += 10'000'000) {
    w.command(0.5, 0.0, 0.0, t);
    w.advance_to(t);
    if (w.pose().x < 1.02) CHECK_FALSE(w.door_closed(0));
    if (w.pose().x > 1.03) CHECK(w.door_closed(0));
  }
  REQUIRE(w.pose().x > 1.1);
  for (int64_t t = 2'600'000'000; t <= 6'000'000'000; t += 10'000'000) {
    w.command(-0.5, 0.0, 0.0, t);  // backing away: it stays shut
    w.advance_to(t);
  }
  CHECK(w.pose().x < 0.5);
  CHECK(w.door_closed(0));
}
