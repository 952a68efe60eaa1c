// The holonomic base: clipping of the translational magnitude and the turn rate, acceleration
// limits, the dead-man stop and the original simulator's keep-last-command behaviour.
#include <catch2/catch.hpp>
#include <cmath>

#include "sim/base_model.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;

TEST_CASE("clip_command limits the magnitude of (vx, vy), not each component", "[sim][base]") {
  const Twist c = clip_command({0.5, 0.5, 2.0}, 0.5, 1.2);
  CHECK(c.vx == Approx(0.5 / std::sqrt(2.0)).epsilon(1e-14));
  CHECK(c.vy == Approx(0.5 / std::sqrt(2.0)).epsilon(1e-14));
  CHECK(c.w == 1.2);
  const Twist d = clip_command({0.3, -0.3, -5.0}, 0.5, 1.2);  // |(0.3, -0.3)| = 0.42 stays
  CHECK(d.vx == 0.3);
  CHECK(d.vy == -0.3);
  CHECK(d.w == -1.2);
  const Twist n = clip_command({NAN, 0.1, 0.1}, 0.5, 1.2);
  CHECK(n.vx == 0.0);
  CHECK(n.vy == 0.0);
  CHECK(n.w == 0.0);
}

TEST_CASE("the world moves at the clipped velocity", "[sim][base]") {
  World w = make_world(empty_map(), drive_scenario());
  w.command(1.0, 1.0, 0.0, 0);
  w.advance_to(100 * kMs);
  CHECK(w.twist().vx == Approx(0.5 / std::sqrt(2.0)));
  CHECK(w.twist().vy == Approx(0.5 / std::sqrt(2.0)));
  CHECK(w.pose().x == Approx(0.05 / std::sqrt(2.0)).margin(1e-12));
  CHECK(w.pose().y == Approx(0.05 / std::sqrt(2.0)).margin(1e-12));
  w.command(0.0, 0.0, 3.0, 100 * kMs);
  w.advance_to(200 * kMs);
  CHECK(w.twist().w == Approx(1.2));
  CHECK(w.pose().theta == Approx(0.12).margin(1e-12));
  w.command(NAN, 0.0, 0.0, 200 * kMs);
  w.advance_to(201 * kMs);
  CHECK(w.twist().vx == 0.0);
  CHECK(w.twist().w == 0.0);
  CHECK(w.non_finite_commands() == 1u);
}

TEST_CASE("acceleration limits ramp the velocity", "[sim][base]") {
  SimParams p = exact_params();
  p.max_linear_accel = 2.0;
  p.max_angular_accel = 6.0;
  World w = make_world(empty_map(), drive_scenario(), p);
  w.command(0.4, 0.0, 0.0, 0);
  w.advance_to(100 * kMs);
  CHECK(w.twist().vx == Approx(0.2).margin(1e-12));
  // Keep the dead-man satisfied.
  w.command(0.4, 0.0, 0.0, 100 * kMs);
  w.advance_to(200 * kMs);
  CHECK(w.twist().vx == Approx(0.4).margin(1e-12));
  // Each substep k (1..200) moves v_k * 1 ms with v_k = 0.002 k.
  CHECK(w.pose().x == Approx(0.002 * 0.001 * 200 * 201 / 2).margin(1e-12));
  // A direction change is limited on the vector: from (0.4, 0) toward (0, 0.4), |dv| <= 2 m/s^2 * t.
  w.command(0.0, 0.4, 0.0, 200 * kMs);
  w.advance_to(250 * kMs);
  const double dvx = w.twist().vx - 0.4, dvy = w.twist().vy;
  CHECK(std::hypot(dvx, dvy) == Approx(0.1).margin(1e-12));
  CHECK(dvy == Approx(-dvx).margin(1e-12));  // along (-1, 1)
  // Turn rate.
  w.command(0.0, 0.0, 1.2, 250 * kMs);
  w.advance_to(350 * kMs);
  CHECK(w.twist().w == Approx(0.6).margin(1e-12));
}

TEST_CASE("dead-man: one command and silence -> the robot stops after 0.2 s", "[sim][base]") {
  SECTION("instant stop without acceleration limits") {
    World w = make_world(empty_map(), drive_scenario());
    w.command(0.3, 0.0, 0.0, 0);
    w.advance_to(200 * kMs);
    CHECK(w.twist().vx == 0.3);
    w.advance_to(1 * kSec);
    CHECK(w.twist().vx == 0.0);
    // Moving during the substeps that start at 0 .. 200 ms (timeout is "longer than 0.2 s").
    CHECK(w.pose().x == Approx(0.3 * 0.201).margin(1e-12));
    CHECK(w.base_twist().vx == 0.0);
  }
  SECTION("decelerates within the acceleration limit") {
    SimParams p = exact_params();
    p.max_linear_accel = 2.0;
    World w = make_world(empty_map(), drive_scenario(), p);
    w.command(0.3, 0.0, 0.0, 0);
    w.advance_to(200 * kMs);
    CHECK(w.twist().vx == Approx(0.3).margin(1e-12));
    w.advance_to(300 * kMs);
    CHECK(w.twist().vx == Approx(0.3 - 2.0 * 0.099).margin(1e-12));
    w.advance_to(360 * kMs);
    CHECK(w.twist().vx == 0.0);
    const double x = w.pose().x;
    w.advance_to(5 * kSec);
    CHECK(w.pose().x == x);
  }
  SECTION("commands within the timeout keep it moving") {
    World w = make_world(empty_map(), drive_scenario());
    for (int k = 0; k < 50; ++k) w.command(0.3, 0.0, 0.0, k * 150 * kMs);
    w.advance_to(7400 * kMs);
    CHECK(w.twist().vx == 0.3);
  }
  SECTION("keep_last_command reproduces the original simulator") {
    SimParams p = exact_params();
    p.keep_last_command = true;
    World w = make_world(empty_map(), drive_scenario(), p);
    w.advance_to(1 * kSec);
    CHECK(w.pose().x == 0.0);  // nothing commanded yet: still
    w.command(0.3, 0.0, 0.0, 1 * kSec);
    w.advance_to(11 * kSec);
    CHECK(w.twist().vx == 0.3);
    CHECK(w.pose().x == Approx(3.0).margin(1e-9));
  }
}

TEST_CASE("the wheel model: equal factors scale the twist, unequal ones couple it", "[sim][base]") {
  SimParams p;
  BaseModel base(p);
  base.set_wheel_factors({1.01, 1.01, 1.01});
  const Twist t = base.distort({0.3, -0.2, 0.5});
  CHECK(t.vx == Approx(0.303).epsilon(1e-12));
  CHECK(t.vy == Approx(-0.202).epsilon(1e-12));
  CHECK(t.w == Approx(0.505).epsilon(1e-12));
  base.set_wheel_factors({1.002, 1.0, 1.0});
  // Pure forward motion with only wheel 0 (drive direction +x) fast: the base turns and speeds up.
  // Wheel surface speeds for (0.5, 0, 0): (0.5, -0.25, -0.25); wheel 0 gives 0.001 extra:
  // vx += 2/3 * 0.001, w -= 0.001 / (3 * 0.1).
  const Twist u = base.distort({0.5, 0.0, 0.0});
  CHECK(u.vx == Approx(0.5 + 2.0 / 3.0 * 0.001).epsilon(1e-12));
  CHECK(u.vy == Approx(0.0).margin(1e-15));
  CHECK(u.w == Approx(-0.001 / 0.3).epsilon(1e-12));
}
