// The 5 cm stop in closed loop: the robot, driven by the monitor's command in a kinematic world with a noisy
// 1000-beam laser, drives into walls straight, sideways, diagonally and turns next to them. It must stop
// with at least 5 cm and, in the straight cases, at most 15 cm (safe, not timid).
#include <catch2/catch.hpp>
#include <cmath>

#include "safety_test_world.hpp"

using namespace pp;
using namespace pp::safety;
using namespace pp::safety::test;
using msgs::SafetyReason;
using msgs::SafetyState;

namespace {

// Robot at the origin heading +x, inside a room whose walls are far except the ones a test adds.
void approach(World& w, const Twist& request, double seconds) {
  w.request = request;
  w.run(seconds);
}

void check_stopped_at_wall(World& w) {
  CHECK(w.min_clearance >= 0.05);
  CHECK(w.true_clearance() <= 0.15);
  CHECK(w.speed() == 0.0);
  CHECK(w.status.state == SafetyState::stopped);
  CHECK(w.status.reason == SafetyReason::clearance);
  CHECK(w.max_speed_seen == Approx(0.5).epsilon(1e-9));  // it did drive at full speed first
  CHECK(w.status.min_clearance >= 0.04);                 // measured with +-1 cm noise
  CHECK(w.status.min_clearance <= 0.15);
}

}  // namespace

TEST_CASE("straight into a wall at 0.5 m/s: stops between 5 and 15 cm", "[safety][stop]") {
  World w;
  w.walls = room(-3.0, -3.0, 1.6, 3.0);  // front wall 1.5 m ahead of the front edge
  approach(w, {0.5, 0.0, 0.0}, 8.0);
  check_stopped_at_wall(w);
  CHECK(std::fabs(w.pose.y) < 1e-9);  // braking kept the direction
  INFO("final clearance " << w.true_clearance());
}

TEST_CASE("a slow laser, with and without motion compensation: still between 5 and 15 cm", "[safety][stop]") {
  // 10 Hz scans, odometry at 100 Hz. With compensation the scan is moved to the present by odometry;
  // without it, the scan's age counts as reaction time. Both must stop safely and not timidly.
  for (bool compensate : {true, false}) {
    SafetyParams p;
    p.scan_max_age = 0.2;
    p.compensate_motion = compensate;
    World w(p);
    w.scan_period = 100 * kMs;
    w.odometry_period = 10 * kMs;
    w.walls = room(-3.0, -3.0, 1.6, 3.0);
    approach(w, {0.5, 0.0, 0.0}, 8.0);
    INFO("compensate " << compensate << " final clearance " << w.true_clearance());
    check_stopped_at_wall(w);
  }
  // Turning next to a wall with the slow laser: the rectangle's corners still stop short.
  for (bool compensate : {true, false}) {
    SafetyParams p;
    p.scan_max_age = 0.2;
    p.compensate_motion = compensate;
    World w(p);
    w.scan_period = 100 * kMs;
    w.odometry_period = 10 * kMs;
    w.walls = room(-3.0, -3.0, 3.0, 0.27);
    approach(w, {0.0, 0.0, 1.2}, 3.0);
    INFO("compensate " << compensate);
    CHECK(w.min_clearance >= 0.05);
    CHECK(w.pose.theta > 0.05);
  }
}

TEST_CASE("sideways into a wall at 0.5 m/s: stops between 5 and 15 cm", "[safety][stop]") {
  World w;
  w.walls = room(-3.0, -3.0, 3.0, 1.7);  // left wall 1.5 m from the left edge
  approach(w, {0.0, 0.5, 0.0}, 8.0);
  check_stopped_at_wall(w);
}

TEST_CASE("sideways to the right and backwards are judged the same way", "[safety][stop]") {
  World w;
  w.walls = room(-3.0, -1.0, 3.0, 3.0);
  approach(w, {0.0, -0.5, 0.0}, 8.0);
  check_stopped_at_wall(w);

  // Backwards the laser is blind (it sees +-2 rad): the robot backs up at most max_unseen_speed, and
  // only into space it has seen. Turned round first, it has seen the wall it then backs towards.
  World b;
  b.walls = room(-3.0, -3.0, 1.0, 3.0);
  approach(b, {0.0, 0.0, 1.2}, M_PI / 1.2 + 0.1);
  approach(b, {}, 0.5);
  REQUIRE(std::fabs(wrap_angle(b.pose.theta - M_PI)) < 0.3);
  b.max_speed_seen = 0.0;
  approach(b, {-0.5, 0.0, 0.0}, 8.0);
  CHECK(b.max_speed_seen == Approx(0.2));
  CHECK(b.min_clearance >= 0.05);
  CHECK(b.true_clearance() <= 0.15);
  CHECK(b.status.reason == SafetyReason::clearance);
}

TEST_CASE("diagonally into a wall at 0.5 m/s: stops between 5 and 15 cm", "[safety][stop]") {
  World w;
  w.walls = room(-3.0, -3.0, 1.6, 3.0);
  const double c = 0.5 / std::sqrt(2.0);
  approach(w, {c, c, 0.0}, 8.0);
  check_stopped_at_wall(w);
  CHECK(w.pose.x == Approx(w.pose.y).epsilon(1e-9));  // scaled, never bent: the path stays diagonal
}

TEST_CASE("diagonally into a corner: stops between 5 and 15 cm from the nearer wall", "[safety][stop]") {
  World w;
  w.walls = room(-3.0, -3.0, 1.6, 1.7);
  const double c = 0.5 / std::sqrt(2.0);
  approach(w, {c, c, 0.0}, 8.0);
  check_stopped_at_wall(w);
}

TEST_CASE("rotating at 1.2 rad/s next to a wall: the corners stop 5 cm short", "[safety][stop]") {
  // Left wall 7 cm from the left edge: a full turn would bring a corner to 0.27 - 0.2236 = 4.6 cm.
  // Noiseless, the rectangle may turn until its y extent 0.2 cos(th) + 0.1 sin(th) reaches 0.22; the laser's
  // +-1 cm noise makes the nearest points look up to 1 cm closer, which takes off up to the turn that a wall
  // at 0.26 would allow.
  const auto turn_to = [](double wall) { return std::atan2(0.1, 0.2) - std::acos((wall - 0.05) / std::sqrt(0.05)); };
  World w;
  w.walls = room(-3.0, -3.0, 3.0, 0.27);
  approach(w, {0.0, 0.0, 1.2}, 3.0);
  CHECK(w.min_clearance >= 0.05);
  CHECK(w.pose.theta > turn_to(0.26));  // turned as far as the noise allows, did not stop at once
  CHECK(w.pose.theta < turn_to(0.27));
  CHECK(w.status.reason == SafetyReason::clearance);
  CHECK(w.max_turn_seen > 0.5);

  // Mirrored (the wall on the right, turning clockwise): the same.
  World m;
  m.walls = room(-3.0, -0.27, 3.0, 3.0);
  approach(m, {0.0, 0.0, -1.2}, 3.0);
  CHECK(m.min_clearance >= 0.05);
  CHECK(-m.pose.theta > turn_to(0.26));
  CHECK(-m.pose.theta < turn_to(0.27));

  // Turning clockwise with the wall on the left swings the rear-left corner towards it, where the wall
  // is at the edge of the laser's view and then behind it: the memory's margin (2 cm) makes the stop
  // earlier, never closer.
  World r;
  r.walls = room(-3.0, -3.0, 3.0, 0.27);
  approach(r, {0.0, 0.0, -1.2}, 3.0);
  CHECK(r.min_clearance >= 0.05);
  CHECK(-r.pose.theta > 0.05);
  CHECK(-r.pose.theta < turn_to(0.27));

  // Nearly noiseless, the turn ends at the rectangle's exact limit (to the 0.1 mm noise and the beam spacing).
  World q;
  q.noise = 1e-4;
  q.walls = room(-3.0, -3.0, 3.0, 0.27);
  approach(q, {0.0, 0.0, 1.2}, 3.0);
  CHECK(q.pose.theta == Approx(turn_to(0.27)).margin(0.005));
  CHECK(q.min_clearance >= 0.05 - 1e-4);
  CHECK(q.velocity.w == 0.0);
  CHECK(q.status.state == SafetyState::stopped);
}

TEST_CASE("rotating at 1.2 rad/s with room to turn is never slowed", "[safety][stop]") {
  // Wall 10 cm from the left edge: the rectangle clears it by 0.3 - 0.2236 = 7.6 cm in every orientation.
  // (A circle of radius 0.2236 would too; the front-wall case in the geometry tests is where they differ.)
  World w;
  w.walls = room(-3.0, -3.0, 3.0, 0.30);
  approach(w, {0.0, 0.0, 1.2}, 1.0);  // the wall stays within the laser's view for this turn
  CHECK(w.min_clearance >= 0.05);
  CHECK(w.max_turn_seen == Approx(1.2));
  CHECK(w.velocity.w == Approx(1.2));
  CHECK(w.status.state == SafetyState::ok);
}

TEST_CASE("turning while driving toward a wall: the arc is swept, then it stops", "[safety][stop]") {
  World w;
  w.walls = room(-3.0, -3.0, 1.2, 3.0);
  approach(w, {0.4, 0.0, 0.3}, 8.0);
  CHECK(w.min_clearance >= 0.05);
  CHECK(w.speed() == 0.0);
}

TEST_CASE("closer than 5 cm: away and along are allowed, toward is stopped", "[safety][stop]") {
  // Start 3 cm from a wall in front (something pushed the robot there).
  auto make = [] {
    World w;
    w.walls = room(-3.0, -3.0, 0.13, 3.0);
    w.run(0.6);  // sensors and heartbeats flow; no request yet
    return w;
  };
  {
    World w = make();
    approach(w, {0.3, 0.0, 0.0}, 1.0);
    CHECK(w.max_speed_seen == 0.0);
    CHECK(w.status.state == SafetyState::stopped);
    CHECK(w.status.reason == SafetyReason::clearance);
    CHECK(w.status.min_clearance < 0.05);
  }
  {
    World w = make();
    approach(w, {-0.2, 0.0, 0.0}, 1.0);  // away backwards: blind and never seen there, so refused
    CHECK(w.pose.x > -0.005);
    CHECK(w.max_speed_seen < 0.01);
  }
  // Inside the margin the monitor compares noisy points with the noisy nearest one, so the true clearance
  // may shrink by a few mm of the +-1 cm noise (then it settles; it does not creep on): bound it by the noise.
  {
    World w = make();
    approach(w, {0.0, 0.3, 0.0}, 1.0);  // along the wall, at full requested speed
    CHECK(w.pose.y > 0.25);
    CHECK(w.min_clearance >= 0.03 - w.noise);
  }
  {
    World w = make();
    approach(w, {0.0, 0.0, 1.0}, 3.0);  // turning swings a front corner into the wall
    CHECK(std::fabs(w.pose.theta) < 0.05);
    CHECK(w.min_clearance >= 0.03 - w.noise);
  }
}

TEST_CASE("a blocked curve falls back to turning on the spot when that is safe", "[safety][stop]") {
  // A post 3 cm ahead of the left half of the front edge. Driving on (even while turning) pushes into it;
  // turning counter-clockwise alone swings the front edge away from it, so the monitor lets the turn through.
  World w;
  w.noise = 1e-4;  // (not 0: identical scans are a frozen laser)
  w.walls = room(-3.0, -3.0, 3.0, 3.0);
  w.walls.push_back({{0.13, 0.10}, {0.13, 0.20}});
  w.run(0.6);
  approach(w, {0.2, 0.0, 0.5}, 0.01);
  CHECK(w.velocity.vx == 0.0);  // the first answer: the turn alone
  CHECK(w.velocity.w > 0.0);
  CHECK(w.status.reason == SafetyReason::clearance);
  CHECK(w.status.state == SafetyState::limiting);
  approach(w, {0.2, 0.0, 0.5}, 0.1);
  CHECK(std::hypot(w.pose.x, w.pose.y) < 1e-3);  // hardly any translation yet
  CHECK(w.pose.theta > 0.005);                   // but it turned
  // The curve's centre (0, 0.4) lies beyond the post, so the curve itself stays blocked; the robot keeps
  // turning on the spot (mixing in what translation is safe) and never closes in on the post.
  approach(w, {0.2, 0.0, 0.5}, 2.0);
  CHECK(w.pose.theta > 0.3);
  CHECK(std::hypot(w.pose.x, w.pose.y) < 0.05);
  CHECK(w.min_clearance >= 0.03 - 2e-4);

  SafetyParams p;
  p.rotate_when_blocked = false;
  World off(p);
  off.noise = 1e-4;
  off.walls = w.walls;
  off.run(0.6);
  approach(off, {0.2, 0.0, 0.5}, 0.3);
  CHECK(off.pose.theta == 0.0);
  CHECK(off.status.state == SafetyState::stopped);
}
