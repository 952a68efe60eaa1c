// Odometry: its own frame from (0,0,0), angle wrapping, and the wheel-factor drift model (which way
// round it goes, how it grows, how large it is for 0.2 % factors).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;

namespace {

// The truth relative to the start pose, which is what odometry estimates.
Pose2 truth_in_odom_frame(const World& w) { return compose(inverse(w.start_pose()), w.pose()); }

void drive_pattern(World& w, int64_t until_ns) {
  for (int64_t t = w.now(); t < until_ns; t += 50 * kMs) {
    const double s = t * 1e-9;
    w.command(0.3 * std::cos(0.7 * s), 0.2 * std::sin(0.3 * s), 1.0 * std::sin(0.5 * s), t);
  }
  w.advance_to(until_ns);
}

}  // namespace

TEST_CASE("without wheel factors odometry equals the truth relative to the start", "[sim][odometry]") {
  SimParams p = exact_params();
  p.max_linear_accel = 2.0;  // includes the ramps
  p.max_angular_accel = 6.0;
  World w = make_world(empty_map(), drive_scenario({1.0, 2.0, 0.5}), p);
  msgs::Odometry odom;
  w.odometry(0, odom);
  CHECK(odom.x == 0.0);
  CHECK(odom.y == 0.0);
  CHECK(odom.theta == 0.0);
  drive_pattern(w, 30 * kSec);
  w.odometry(30 * kSec, odom);
  const Pose2 rel = truth_in_odom_frame(w);
  CHECK(odom.x == Approx(rel.x).margin(1e-9));
  CHECK(odom.y == Approx(rel.y).margin(1e-9));
  CHECK(odom.theta == Approx(rel.theta).margin(1e-9));
  CHECK(odom.header.stamp_ns == 30 * kSec);
  CHECK(odom.header.seq == 2u);
  CHECK(std::hypot(rel.x, rel.y) > 0.5);  // it did go somewhere
  CHECK(odom.vx == w.base_twist().vx);
}

TEST_CASE("odometry angle stays wrapped to -pi exclusive, pi inclusive", "[sim][odometry]") {
  World w = make_world(empty_map(), drive_scenario({0.0, 0.0, 3.0}));
  msgs::Odometry odom;
  for (int k = 0; k < 300; ++k) {
    const int64_t t = k * 33 * kMs;
    w.command(0.0, 0.0, 1.2, t);
    w.odometry(t, odom);
    REQUIRE(odom.theta > -kPi);
    REQUIRE(odom.theta <= kPi);
    REQUIRE(w.pose().theta > -kPi);
    REQUIRE(w.pose().theta <= kPi);
  }
  w.odometry(10 * kSec, odom);
  // 1.2 rad/s all along: the commands came every 33 ms, within the dead-man timeout.
  const double turned = 1.2 * 10.0;
  CHECK(odom.theta == Approx(wrap_angle(turned)).margin(1e-9));
  CHECK(w.pose().theta == Approx(wrap_angle(3.0 + turned)).margin(1e-9));
}

TEST_CASE("drift direction: odometry reports the commanded motion, the truth is distorted", "[sim][odometry]") {
  SimParams p = exact_params();
  p.wheel_factor_max = 0.002;
  p.wheel_factor_period_s = 6.0;
  World w = make_world(empty_map(), drive_scenario({}, 3), p);
  const auto f = w.wheel_factors();
  for (double k : f) {
    CHECK(k >= 0.998);
    CHECK(k <= 1.002);
  }
  CHECK((f[0] != f[1] && f[1] != f[2]));
  BaseModel model(p);
  model.set_wheel_factors(f);
  const Twist expected = model.distort({0.5, 0.0, 0.0});
  for (int64_t t = 0; t < 5 * kSec; t += 100 * kMs) w.command(0.5, 0.0, 0.0, t);
  w.advance_to(5 * kSec);
  msgs::Odometry odom;
  w.odometry(5 * kSec, odom);
  // Odometry: exactly the commanded straight line.
  CHECK(odom.x == Approx(0.5 * 5.0).margin(1e-9));
  CHECK(odom.y == 0.0);
  CHECK(odom.theta == 0.0);
  // Truth: the distorted twist (constant within the first 6 s period).
  CHECK(w.pose().theta == Approx(expected.w * 5.0).margin(1e-12));
  CHECK(w.twist().vx == expected.vx);
  CHECK(w.pose().theta != 0.0);
}

TEST_CASE("drift grows with distance and has the size 0.2 % wheel factors give", "[sim][odometry]") {
  // Straight ahead at 0.5 m/s for 60 s, 24 seeds. Per 6 s period, the heading rate error is
  // -(0.5 e0 - 0.25 e1 - 0.25 e2) / (3 * 0.1) with e ~ U(-0.002, 0.002): sd 0.00236 rad/s, so
  // the heading error after 10 periods has sd 0.0447 rad. Hard bounds (all e at their limit):
  // |heading rate error| <= 0.00667 rad/s, |speed error| <= 0.00116 m/s, hence
  // |heading error(60 s)| <= 0.4 rad and |position error| <= 0.07 + 0.5 * 0.00667 * 60^2 / 2 m.
  auto run = [](uint64_t seed, double factor_max, double* heading_err, double* pos_err_20, double* pos_err_60) {
    SimParams p = exact_params();
    p.wheel_factor_max = factor_max;
    World w = make_world(empty_map(), drive_scenario({}, seed), p);
    msgs::Odometry odom;
    for (int64_t t = 0; t <= 60 * kSec; t += 100 * kMs) {
      w.command(0.5, 0.0, 0.0, t);
      if (t == 20 * kSec || t == 60 * kSec) {
        w.odometry(t, odom);
        const Pose2 rel = truth_in_odom_frame(w);
        const double e = std::hypot(odom.x - rel.x, odom.y - rel.y);
        *(t == 20 * kSec ? pos_err_20 : pos_err_60) = e;
        if (t == 60 * kSec) *heading_err = wrap_angle(rel.theta - odom.theta);
      }
    }
  };
  double sum_sq_heading = 0.0, mean20 = 0.0, mean60 = 0.0;
  const int n = 24;
  for (int s = 1; s <= n; ++s) {
    double h = 0, e20 = 0, e60 = 0;
    run(static_cast<uint64_t>(s), 0.002, &h, &e20, &e60);
    INFO("seed " << s);
    CHECK(std::abs(h) <= 0.4);
    CHECK(e60 <= 0.07 + 0.5 * 0.00667 * 3600 / 2);
    CHECK(e60 > 0.0);
    sum_sq_heading += h * h;
    mean20 += e20 / n;
    mean60 += e60 / n;
    // Doubling the factors (same seed, same draws) doubles the heading error.
    double h2 = 0, d20 = 0, d60 = 0;
    run(static_cast<uint64_t>(s), 0.004, &h2, &d20, &d60);
    CHECK(h2 == Approx(2.0 * h).epsilon(0.01));
  }
  const double rms_heading = std::sqrt(sum_sq_heading / n);
  CHECK(rms_heading > 0.0447 / 2);
  CHECK(rms_heading < 0.0447 * 2);
  CHECK(mean60 > 2.0 * mean20);  // drift grows faster than linearly (heading error integrates)
  CHECK(mean60 > 0.05);
  CHECK(mean60 < 2.0);
}

TEST_CASE("odometry noise is an extra random walk, deterministic per seed", "[sim][odometry]") {
  SimParams p = exact_params();
  p.odom_noise_xy = 0.01;
  p.odom_noise_theta = 0.01;
  auto final_odom = [&](uint64_t seed) {
    World w = make_world(empty_map(), drive_scenario({}, seed), p);
    msgs::Odometry odom;
    for (int64_t t = 0; t <= 10 * kSec; t += 33 * kMs) {
      w.command(0.3, 0.0, 0.2, t);
      w.odometry(t, odom);
    }
    return odom;
  };
  const msgs::Odometry a = final_odom(5), b = final_odom(5), c = final_odom(6);
  CHECK(a.x == b.x);
  CHECK(a.theta == b.theta);
  CHECK(a.x != c.x);
}
