// No driving through anything: a motion into an obstacle stops at contact and is recorded, for
// straight, sideways and rotating motion, and for an actor that moves into the robot.
#include <catch2/catch.hpp>
#include <cmath>

#include "sim/synthetic_maps.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;

TEST_CASE("driving into a wall stops at contact", "[sim][contact]") {
  World w = make_world(square_room(2.0), drive_scenario({0.0, 0.0, 0.0}));
  CHECK_FALSE(w.in_contact());
  double min_clearance = INFINITY;
  for (int64_t t = 0; t < 6 * kSec; t += 10 * kMs) {
    w.command(0.5, 0.0, 0.0, t);
    min_clearance = std::min(min_clearance, w.clearance());
    REQUIRE(w.pose().x <= 1.9);
  }
  CHECK(w.pose().x == Approx(1.9).margin(1e-6));
  CHECK(w.pose().y == 0.0);
  CHECK(w.in_contact());
  CHECK(w.contact_events() == 1u);
  CHECK(w.clearance() < 1e-6);
  CHECK(min_clearance >= 0.0);
  CHECK(w.twist().vx == 0.0);
  CHECK(w.consume_contact());
  // Backing off ends the contact.
  for (int64_t t = 6 * kSec; t < 7 * kSec; t += 10 * kMs) w.command(-0.3, 0.0, 0.0, t);
  w.advance_to(7 * kSec);
  CHECK_FALSE(w.in_contact());
  CHECK(w.consume_contact());  // the contact at the start of this interval
  CHECK_FALSE(w.consume_contact());
  CHECK(w.pose().x == Approx(1.9 - 0.3).margin(1e-5));
}

TEST_CASE("sideways and diagonal motion also stop at contact", "[sim][contact]") {
  World w = make_world(square_room(2.0), drive_scenario({0.0, 0.0, 0.0}));
  for (int64_t t = 0; t < 6 * kSec; t += 10 * kMs) w.command(0.0, -0.5, 0.0, t);
  CHECK(w.pose().y == Approx(-1.8).margin(1e-6));  // side at y = -0.2 from the centre
  CHECK(w.in_contact());
  World d = make_world(square_room(2.0), drive_scenario({0.0, 0.0, 0.0}));
  for (int64_t t = 0; t < 10 * kSec; t += 10 * kMs) d.command(0.3, 0.3, 0.0, t);
  // Stops at the first wall it meets: the side at y = 1.8 (0.2 half-width), x = y there.
  CHECK(d.pose().y == Approx(1.8).margin(1e-6));
  CHECK(d.pose().x == Approx(1.8).margin(1e-6));
  CHECK(d.contact_events() == 1u);
}

TEST_CASE("rotating next to a wall stops when a corner touches it", "[sim][contact]") {
  World w = make_world(square_room(2.0), drive_scenario({1.85, 0.0, 0.0}));
  for (int64_t t = 0; t < 3 * kSec; t += 10 * kMs) w.command(0.0, 0.0, 1.0, t);
  // The corner (0.1, -0.2) reaches x = 2 when 0.1 cos a + 0.2 sin a = 0.15.
  const double a = std::asin(0.15 / std::sqrt(0.05)) - std::atan2(0.1, 0.2);
  CHECK(w.pose().theta == Approx(a).margin(1e-6));
  CHECK(w.pose().x == 1.85);
  CHECK(w.in_contact());
  CHECK(w.clearance() < 1e-6);
}

TEST_CASE("an actor moving into the robot is a contact and the robot can leave", "[sim][contact]") {
  scenario::Scenario sc = drive_scenario({0.0, 0.0, 0.0});
  scenario::Actor a;
  a.init_pose = {0.0, 1.0, 0.0};
  a.final_pose = {0.0, -1.0, 0.0};
  a.velocity = 0.5;
  a.trigger_radius = 2.0;
  SimParams p = exact_params();
  p.actor_pause_margin_m = -1.0;
  sc.actors.push_back(a);
  World w = make_world(empty_map(), sc, p);
  w.advance_to(1 * kSec);  // actor centre at y = 0.5005: its bottom at 0.35 > 0.2
  CHECK_FALSE(w.in_contact());
  w.advance_to(2 * kSec);  // now it overlaps the robot
  CHECK(w.in_contact());
  CHECK(w.contact_events() == 1u);
  CHECK(w.pose().x == 0.0);  // not pushed
  CHECK(w.pose().y == 0.0);
  for (int64_t t = 2 * kSec; t < 4 * kSec; t += 10 * kMs) w.command(0.5, 0.0, 0.0, t);
  CHECK(w.pose().x > 0.9);  // backing out of an overlap is allowed
}
