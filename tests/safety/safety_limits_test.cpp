// Limits on the request: speed magnitude (direction kept), turn rate, both together (curvature kept),
// acceleration and braking relative to the last output, 0.3 m/s near dynamic obstacles or when the
// Obstacles input is stale, the blind rear, and which limit is reported when several apply.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "safety_test_world.hpp"

using namespace pp;
using namespace pp::safety;
using namespace pp::safety::test;
using Catch::Matchers::WithinAbs;
using msgs::SafetyReason;
using msgs::SafetyState;

namespace {

// A robot in the middle of a 9 m room (every beam returns), every input flowing, running for a while.
World open_room() {
  World w;
  w.walls = room(-4.5, -4.5, 4.5, 4.5);
  w.run(0.2);
  w.cycle();  // from here on, steps are exactly 10 ms apart
  return w;
}

void settle(World& w, const Twist& request, int cycles = 150) {
  w.request = request;
  for (int i = 0; i < cycles; ++i) w.cycle();
}

bool has(const msgs::SafetyStatus& s, SafetyReason r) { return (s.active_faults & reason_bit(r)) != 0; }

}  // namespace

TEST_CASE("translation is clipped by magnitude, keeping its direction", "[safety][limits]") {
  World w = open_room();
  settle(w, {0.6, 0.8, 0.0});  // 1 m/s at 53 degrees
  CHECK_THAT(w.velocity.vx, WithinAbs(0.3, 1e-12));
  CHECK_THAT(w.velocity.vy, WithinAbs(0.4, 1e-12));
  CHECK(w.velocity.w == 0.0);
  CHECK(w.status.state == SafetyState::limiting);
  CHECK(w.status.reason == SafetyReason::speed_limit);
  CHECK_THAT(w.status.scale, WithinAbs(0.5, 1e-12));
  CHECK(has(w.status, SafetyReason::speed_limit));
  CHECK(w.status.vx == w.command.vx);
  // Components of 0.45 each are fine one by one but 0.636 m/s together: clipped to 0.5.
  settle(w, {0.45, -0.45, 0.0});
  CHECK_THAT(w.speed(), WithinAbs(0.5, 1e-12));
  CHECK_THAT(w.velocity.vx, WithinAbs(-w.velocity.vy, 1e-12));
}

TEST_CASE("turn rate is clipped to 1.2 rad/s, and a curve keeps its curvature", "[safety][limits]") {
  World w = open_room();
  settle(w, {0.0, 0.0, -3.0});
  CHECK_THAT(w.velocity.w, WithinAbs(-1.2, 1e-12));
  CHECK(w.status.reason == SafetyReason::speed_limit);
  CHECK_THAT(w.status.scale, WithinAbs(0.4, 1e-12));  // each part normalised by its limit: 1.2/3
  // 0.5 m/s with 2.4 rad/s: the turn needs a factor 0.5, applied to the whole twist.
  settle(w, {0.5, 0.0, 2.4});
  CHECK_THAT(w.velocity.vx, WithinAbs(0.25, 1e-12));
  CHECK_THAT(w.velocity.w, WithinAbs(1.2, 1e-12));
  // Within the limits nothing changes and the state is ok.
  settle(w, {0.3, 0.1, 0.7});
  CHECK_THAT(w.velocity.vx, WithinAbs(0.3, 1e-12));
  CHECK_THAT(w.velocity.vy, WithinAbs(0.1, 1e-12));
  CHECK_THAT(w.velocity.w, WithinAbs(0.7, 1e-12));
  CHECK(w.status.state == SafetyState::ok);
  CHECK(w.status.reason == SafetyReason::none);
  CHECK(w.status.active_faults == 0);
  CHECK(w.status.scale == 1.0);
  CHECK(w.command.source == msgs::CommandSource::control);
}

TEST_CASE("acceleration and braking are limited relative to the last output", "[safety][limits]") {
  World w = open_room();
  w.request = {0.5, 0.0, 0.0};
  w.cycle();
  CHECK_THAT(w.velocity.vx, WithinAbs(0.01, 1e-12));  // 1.0 m/s^2 * 10 ms
  CHECK(w.status.reason == SafetyReason::accel_limit);
  CHECK(w.status.state == SafetyState::limiting);
  for (int i = 0; i < 48; ++i) w.cycle();
  CHECK_THAT(w.velocity.vx, WithinAbs(0.49, 1e-9));
  w.cycle();
  CHECK_THAT(w.velocity.vx, WithinAbs(0.5, 1e-12));
  CHECK(w.status.state == SafetyState::ok);
  // Braking at 2.0 m/s^2.
  w.request = {};
  w.cycle();
  CHECK_THAT(w.velocity.vx, WithinAbs(0.48, 1e-9));
  for (int i = 0; i < 24; ++i) w.cycle();
  CHECK(w.velocity.vx == 0.0);
  CHECK(w.status.state == SafetyState::ok);
  // Turning: 3 rad/s^2 up, 6 rad/s^2 down.
  w.request = {0.0, 0.0, 1.2};
  w.cycle();
  CHECK_THAT(w.velocity.w, WithinAbs(0.03, 1e-12));
  for (int i = 0; i < 60; ++i) w.cycle();
  CHECK_THAT(w.velocity.w, WithinAbs(1.2, 1e-12));
  w.request = {};
  w.cycle();
  CHECK_THAT(w.velocity.w, WithinAbs(1.14, 1e-9));
  for (int i = 0; i < 30; ++i) w.cycle();
  // Both at once: the ramp goes straight to the target in twist space, at the pace of the slower part
  // (0.5 s for 0.5 m/s versus 0.4 s for 1.2 rad/s), so every intermediate twist has the target's curvature.
  w.request = {0.5, 0.0, 1.2};
  w.cycle();
  CHECK_THAT(w.velocity.vx, WithinAbs(0.01, 1e-12));
  CHECK_THAT(w.velocity.w, WithinAbs(0.024, 1e-12));
}

TEST_CASE("at most 0.3 m/s while a dynamic obstacle is within 0.8 m", "[safety][limits]") {
  World w = open_room();
  w.obstacle_present = true;
  w.obstacle_distance = 0.7;
  // Turning is not limited by it (only the translation is): a pure turn passes.
  settle(w, {0.0, 0.0, 1.2});
  CHECK_THAT(w.velocity.w, WithinAbs(1.2, 1e-12));
  CHECK(w.status.state == SafetyState::ok);
  settle(w, {0.0, 0.5, 0.0});
  CHECK_THAT(w.speed(), WithinAbs(0.3, 1e-12));
  CHECK_THAT(w.velocity.vy, WithinAbs(0.3, 1e-12));
  CHECK(w.status.reason == SafetyReason::dynamic_near);
  CHECK_THAT(w.status.scale, WithinAbs(0.6, 1e-12));
  CHECK(has(w.status, SafetyReason::dynamic_near));
  CHECK_FALSE(has(w.status, SafetyReason::speed_limit));
  // Farther than 0.8 m, or a static obstacle: no limit.
  w.obstacle_distance = 0.81;
  settle(w, {0.5, 0.0, 0.0});
  CHECK_THAT(w.speed(), WithinAbs(0.5, 1e-12));
  w.obstacle_distance = 0.3;
  w.obstacle_dynamic = false;
  settle(w, {0.5, 0.0, 0.0});
  CHECK_THAT(w.speed(), WithinAbs(0.5, 1e-12));
  CHECK(w.status.state == SafetyState::ok);
}

TEST_CASE("stale or missing Obstacles: assume a dynamic obstacle is near", "[safety][limits]") {
  World w = open_room();
  settle(w, {0.5, 0.0, 0.0});
  REQUIRE(w.speed() == Approx(0.5));
  w.send_obstacles = false;
  settle(w, {0.5, 0.0, 0.0}, 20);  // 0.2 s: still fresh enough (max age 0.25 s)
  CHECK_THAT(w.speed(), WithinAbs(0.5, 1e-12));
  settle(w, {0.5, 0.0, 0.0}, 20);
  CHECK(w.speed() < 0.5);  // braking toward 0.3
  settle(w, {0.5, 0.0, 0.0}, 20);
  CHECK_THAT(w.speed(), WithinAbs(0.3, 1e-12));
  CHECK(w.status.reason == SafetyReason::dynamic_near);
  // Never received at all.
  World fresh;
  fresh.walls = room(-4.5, -4.5, 4.5, 4.5);
  fresh.send_obstacles = false;
  fresh.run(0.6);
  settle(fresh, {0.5, 0.0, 0.0});
  CHECK_THAT(fresh.speed(), WithinAbs(0.3, 1e-12));
  CHECK(fresh.status.reason == SafetyReason::dynamic_near);
}

TEST_CASE("several limits: compared as scale factors of the same command, never m/s against rad/s",
          "[safety][limits]") {
  World w = open_room();
  w.obstacle_present = true;
  // Turn limit needs 1.2/2.4 = 0.5, dynamic limit 0.3/0.4 = 0.75: the turn limit binds.
  settle(w, {0.4, 0.0, 2.4});
  CHECK_THAT(w.velocity.vx, WithinAbs(0.2, 1e-12));
  CHECK_THAT(w.velocity.w, WithinAbs(1.2, 1e-12));
  CHECK(w.status.reason == SafetyReason::speed_limit);
  CHECK(has(w.status, SafetyReason::dynamic_near));  // active, but not binding
  // Turn limit 1.2/1.3 = 0.923, dynamic 0.3/0.5 = 0.6: the dynamic limit binds, for the whole twist.
  settle(w, {0.5, 0.0, 1.3});
  CHECK_THAT(w.velocity.vx, WithinAbs(0.3, 1e-12));
  CHECK_THAT(w.velocity.w, WithinAbs(0.78, 1e-12));
  CHECK(w.status.reason == SafetyReason::dynamic_near);
  CHECK(has(w.status, SafetyReason::speed_limit));
}

TEST_CASE("backwards into the laser's blind side: at most max_unseen_speed", "[safety][limits]") {
  World w = open_room();
  settle(w, {0.0, 0.0, 1.2}, 560);  // a full turn and a bit: it has seen all round
  settle(w, {0.0, 0.0, 0.0}, 50);
  settle(w, {-0.5, 0.1, 0.0});
  CHECK_THAT(w.velocity.vx, WithinAbs(-0.2, 1e-12));
  CHECK_THAT(w.velocity.vy, WithinAbs(0.04, 1e-12));
  CHECK(w.status.reason == SafetyReason::clearance);
  CHECK(w.status.state == SafetyState::limiting);
}

TEST_CASE("requests beyond the limits are clipped; absurd or non-finite ones stop the robot", "[safety][limits]") {
  World w = open_room();
  settle(w, {4.0, 0.0, 0.0});  // 8x: clipped
  CHECK_THAT(w.speed(), WithinAbs(0.5, 1e-12));
  CHECK(w.status.reason == SafetyReason::speed_limit);
  const double bad[][3] = {{5.1, 0.0, 0.0},
                           {0.0, 0.0, 12.1},
                           {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0},
                           {0.0, std::numeric_limits<double>::infinity(), 0.0},
                           {0.1, 0.0, -std::numeric_limits<double>::infinity()}};
  for (const auto& b : bad) {
    World v = open_room();
    settle(v, {0.5, 0.0, 0.0});
    settle(v, {b[0], b[1], b[2]}, 1);
    CHECK(v.status.reason == SafetyReason::command_invalid);
    CHECK(v.status.state == SafetyState::stopping);
    CHECK(v.status.scale == 0.0);
    CHECK(v.command.source == msgs::CommandSource::safety);
    CHECK(std::isfinite(v.command.vx));
    CHECK(std::isfinite(v.command.vy));
    CHECK(std::isfinite(v.command.w));
    CHECK_THAT(v.speed(), WithinAbs(0.48, 1e-9));  // braking at 2 m/s^2, not a jump
  }
}
