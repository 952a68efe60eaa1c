// Localizer API: initial state, no-return handling, odometry propagation
// (wrap, jumps), global re-localization, the bus message, and no heap allocation per update.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>

#include "../support/allocation_counter.hpp"
#include "sim_fixture.hpp"

using namespace pp;
using namespace pp::localization;

namespace {
msgs::Odometry odom_at(double x, double y, double theta) {
  msgs::Odometry o;
  o.x = x;
  o.y = y;
  o.theta = theta;
  return o;
}
}  // namespace

TEST_CASE("localizer: starts spread over the start area, not converged") {
  const map::Map m = loctest::make_test_map();
  Localizer loc(m, LocalizationParams{});
  const Estimate e = loc.estimate();
  CHECK_FALSE(e.converged);
  CHECK(e.particles == 5000);
  CHECK(e.spread_xy == Approx(std::sqrt(2.0 / 12.0)).epsilon(0.03));
  CHECK(e.spread_theta > 2.0);
  CHECK(e.cov[0] == Approx(1.0 / 12.0).epsilon(0.05));
  CHECK(e.match_score == 0.0);
}

TEST_CASE("localizer: a scan without enough returns is rejected, whatever the bad values") {
  const map::Map m = loctest::make_test_map();
  Localizer loc(m, LocalizationParams{});
  msgs::LaserScan scan{};
  scan.angle_min = -2.0;
  scan.angle_increment = 4.0 / 999.0;
  scan.range_min = 0.01f;
  scan.range_max = 10.0f;
  scan.count = 1000;
  const float bad[5] = {0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(), 20.0f,
                        0.005f};
  for (int i = 0; i < 1000; ++i) scan.ranges[i] = bad[i % 5];
  for (int i = 0; i < 20; ++i) scan.ranges[i * 50] = 2.0f;  // 20 valid beams < min_valid_beams
  loc.on_scan(scan);
  CHECK(loc.stats().scans == 1);
  CHECK(loc.stats().scans_rejected == 1);
  CHECK(loc.stats().filter_updates == 0);
  CHECK_FALSE(loc.estimate().converged);
  scan.count = 0;
  loc.on_scan(scan);
  CHECK(loc.stats().scans_rejected == 2);
}

TEST_CASE("localizer: odometry deltas propagate the estimate, across the angle wrap") {
  const map::Map m = loctest::make_test_map();
  Localizer loc(m, LocalizationParams{});
  loc.on_odometry(odom_at(5.0, -2.0, 3.1));
  const Pose2 p0 = loc.estimate().pose;
  // 0.1 m forward along the odometry heading while turning from 3.1 to -3.1 (a +0.083 rad turn).
  loc.on_odometry(odom_at(5.0 + 0.1 * std::cos(3.1), -2.0 + 0.1 * std::sin(3.1), -3.1));
  const Pose2 p1 = loc.estimate().pose;
  CHECK(wrap_angle(p1.theta - p0.theta) == Approx(2 * kPi - 6.2).margin(1e-9));
  CHECK(p1.x - p0.x == Approx(0.1 * std::cos(p0.theta)).margin(1e-9));
  CHECK(p1.y - p0.y == Approx(0.1 * std::sin(p0.theta)).margin(1e-9));
  CHECK(loc.stats().odometry_jumps == 0);
}

TEST_CASE("localizer: an odometry jump is counted and not integrated") {
  const map::Map m = loctest::make_test_map();
  Localizer loc(m, LocalizationParams{});
  loc.on_odometry(odom_at(0.0, 0.0, 0.0));
  const Pose2 p0 = loc.estimate().pose;
  loc.on_odometry(odom_at(5.0, 0.0, 0.0));
  CHECK(loc.stats().odometry_jumps == 1);
  CHECK(loc.estimate().pose.x == p0.x);
  CHECK(loc.estimate().pose.y == p0.y);
  loc.on_odometry(odom_at(5.01, 0.0, 0.0));  // normal motion after the jump integrates again
  CHECK(std::hypot(loc.estimate().pose.x - p0.x, loc.estimate().pose.y - p0.y) == Approx(0.01).margin(1e-9));
  loc.on_odometry(odom_at(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0));
  CHECK(loc.stats().odometry_jumps == 2);
}

TEST_CASE("localizer: relocalize_global forgets the pose; to_message carries the estimate") {
  const map::Map m = loctest::make_test_map();
  Localizer loc(m, LocalizationParams{});
  loctest::Drive drive(loctest::world_from_map(m, true), {1.3, 1.45, 2.5}, 0.01, 0.01, 0.01, 21);
  for (int k = 0; k < 30; ++k) drive.step(loc, {0.0, 0.0, 0.5});
  REQUIRE(loc.estimate().converged);
  const msgs::PoseEstimate msg = to_message(loc.estimate(), msgs::Header{123, 7});
  CHECK(msg.header.stamp_ns == 123);
  CHECK(msg.header.seq == 7);
  CHECK(msg.x == loc.estimate().pose.x);
  CHECK(msg.theta == loc.estimate().pose.theta);
  CHECK(msg.covariance[4] == loc.estimate().cov[4]);
  CHECK(msg.converged);
  loc.relocalize_global();
  CHECK_FALSE(loc.estimate().converged);
  CHECK(loc.estimate().particles == 5000);
  CHECK(loc.estimate().spread_xy > 1.5);
  CHECK(loc.stats().global_relocalizations == 1);
}

TEST_CASE("localizer: updates make no heap allocation") {
  const map::Map m = loctest::make_test_map();
  Localizer loc(m, LocalizationParams{});
  loctest::World world = loctest::world_from_map(m, true);
  Rng rng(5);
  msgs::LaserScan scan{};
  Pose2 truth{1.3, 1.45, 2.5}, od{};
  long during = 0;
  for (int k = 0; k < 200; ++k) {
    const Pose2 d = k < 100 ? Pose2{0.0, 0.0, 0.03} : Pose2{0.012, 0.004, 0.0};
    truth = compose(truth, d);
    od = compose(od, d);
    loctest::cast_scan(world, truth, 0.01, rng, scan);
    const msgs::Odometry o = odom_at(od.x, od.y, od.theta);
    const long before = test::g_allocations;
    test::g_counting = true;
    loc.on_odometry(o);
    loc.on_scan(scan);
    if (k == 150) loc.relocalize_global();
    (void)loc.estimate();
    test::g_counting = false;
    during += test::g_allocations - before;
  }
  CHECK(loc.stats().filter_updates > 100);
  CHECK(loc.stats().resamplings > 10);
  CHECK(during == 0);
}

namespace {
// Heading RMSE (rad) of the estimate at odometry time, after 60 scans, for a robot turning at
// 1 rad/s while sliding sideways; each scan is taken half an odometry period before the odometry
// sample that is delivered ahead of it. With use_stamps false every stamp is 0.
double heading_rmse_with_late_scans(bool use_stamps) {
  const map::Map m = loctest::make_test_map();
  Localizer loc(m, LocalizationParams{});
  const loctest::World world = loctest::world_from_map(m, true);
  Rng rng(8);
  msgs::LaserScan scan{};
  const double dt = 1.0 / 60.0;  // half an odometry period
  const Pose2 twist{0.0, 0.3, 1.0};
  Pose2 truth{1.3, 1.45, 0.0}, od{};
  double sum = 0.0;
  int count = 0;
  for (int k = 1; k <= 2 * 240; ++k) {
    const Pose2 step{twist.x * dt, twist.y * dt, twist.theta * dt};
    truth = compose(truth, step);
    od = compose(od, step);
    const int64_t stamp = use_stamps ? static_cast<int64_t>(k) * 16666667 : 0;
    if (k % 2 == 1) {
      loctest::cast_scan(world, truth, 0.01, rng, scan);  // taken now, delivered after the next odometry
      scan.header.stamp_ns = stamp;
      continue;
    }
    msgs::Odometry o = odom_at(od.x, od.y, od.theta);
    o.header.stamp_ns = stamp;
    loc.on_odometry(o);
    loc.on_scan(scan);
    if (k > 120) {
      const double e = wrap_angle(loc.estimate().pose.theta - truth.theta);
      sum += e * e;
      ++count;
    }
  }
  REQUIRE(loc.estimate().converged);
  return std::sqrt(sum / count);
}
}  // namespace

TEST_CASE("localizer: a scan is placed in time by its stamp, odometry may run ahead") {
  const double with = heading_rmse_with_late_scans(true);
  const double without = heading_rmse_with_late_scans(false);
  std::printf("[stamps] heading rmse with stamps %.3f deg, without %.3f deg\n", with * 180.0 / kPi,
              without * 180.0 / kPi);
  CHECK(with < 0.1 * kPi / 180.0);
  CHECK(without > 0.5 * kPi / 180.0);  // the half-period lag the stamps remove
}
