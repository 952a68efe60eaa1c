// Particle filter steps: the KLD bound, the omnidirectional motion model, the sensor model's
// preference, low-variance resampling down to min_particles, and injection into free space.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "sim_fixture.hpp"

using namespace pp;
using namespace pp::localization;

namespace {
struct Fixture {
  explicit Fixture(LocalizationParams p = {}) : params(p) {}
  map::Map map = loctest::make_test_map();
  LocalizationParams params;
  LikelihoodField field{map::static_segments(map), all_door_segments(map), map.bounds, map.start_area, params};
  ParticleFilter filter{field, params, map.start_area};
};

LocalizationParams noiseless() {
  LocalizationParams p;
  p.alpha_xx = p.alpha_xy = p.alpha_xt = p.alpha_tt = p.alpha_tx = 0.0;
  p.jitter_xy = p.jitter_theta = 0.0;
  return p;
}

// Robot-frame end points of a noiseless scan from pose.
int scan_points(const map::Map& m, const Pose2& pose, std::vector<double>& bx, std::vector<double>& by) {
  Rng rng(1);
  msgs::LaserScan scan{};
  loctest::cast_scan(loctest::world_from_map(m, true), pose, 0.0, rng, scan);
  bx.clear();
  by.clear();
  for (uint32_t i = 0; i < scan.count; ++i) {
    if (!(scan.ranges[i] > scan.range_min && scan.ranges[i] < scan.range_max)) continue;
    const double a = scan.angle_min + i * scan.angle_increment;
    bx.push_back(scan.ranges[i] * std::cos(a));
    by.push_back(scan.ranges[i] * std::sin(a));
  }
  return static_cast<int>(bx.size());
}

double stddev(const ParticleFilter& f, int which) {
  double s = 0.0, s2 = 0.0;
  for (int i = 0; i < f.size(); ++i) {
    const double v = which == 0 ? f.x(i) : (which == 1 ? f.y(i) : f.theta(i));
    s += v;
    s2 += v * v;
  }
  const double m = s / f.size();
  return std::sqrt(std::max(0.0, s2 / f.size() - m * m));
}
}  // namespace

TEST_CASE("filter: KLD bound matches the formula's values") {
  CHECK(ParticleFilter::kld_bound(2, 0.05, 2.33) == Approx(66.0393650827).epsilon(1e-9));
  CHECK(ParticleFilter::kld_bound(10, 0.05, 2.33) == Approx(217.2447512581).epsilon(1e-9));
  CHECK(ParticleFilter::kld_bound(100, 0.05, 2.33) == Approx(1347.1813283279).epsilon(1e-9));
  CHECK(ParticleFilter::kld_bound(1000, 0.05, 2.33) == Approx(11060.9619240423).epsilon(1e-9));
  CHECK(ParticleFilter::kld_bound(1, 0.05, 2.33) == 1.0);
}

TEST_CASE("filter: the motion model applies the robot-frame delta, holonomic, with wrap") {
  Fixture f(noiseless());
  Rng rng(1);
  const Pose2 start[2] = {{1.0, 1.0, kPi / 2}, {2.0, 2.0, 3.1}};
  f.filter.set_particles(start, 2);
  f.filter.predict({0.5, 0.2, 0.1}, false, rng);
  CHECK(f.filter.x(0) == Approx(0.8).margin(1e-12));  // forward is +y, left is -x
  CHECK(f.filter.y(0) == Approx(1.5).margin(1e-12));
  CHECK(f.filter.theta(0) == Approx(kPi / 2 + 0.1).margin(1e-12));
  CHECK(f.filter.theta(1) == Approx(3.2 - 2 * kPi).margin(1e-12));
}

TEST_CASE("filter: motion noise is proportional to the motion on each axis") {
  LocalizationParams p = noiseless();
  p.alpha_xx = 0.1;
  Fixture f(p);
  Rng rng(2);
  std::vector<Pose2> poses(5000, Pose2{3.0, 2.0, 0.0});
  f.filter.set_particles(poses.data(), 5000);
  f.filter.predict({1.0, 0.0, 0.0}, false, rng);
  CHECK(stddev(f.filter, 0) == Approx(0.1).epsilon(0.05));
  CHECK(stddev(f.filter, 1) == Approx(0.0).margin(1e-9));
  CHECK(stddev(f.filter, 2) == Approx(0.0).margin(1e-9));
  f.filter.set_particles(poses.data(), 5000);
  f.filter.predict({0.0, 1.0, 0.0}, false, rng);  // sideways: the base is holonomic
  CHECK(stddev(f.filter, 0) == Approx(0.0).margin(1e-9));
  CHECK(stddev(f.filter, 1) == Approx(0.1).epsilon(0.05));
}

TEST_CASE("filter: the sensor model prefers the true pose") {
  Fixture f;
  const Pose2 truth{2.5, 2.0, 0.7};
  std::vector<double> bx, by;
  const int n = scan_points(f.map, truth, bx, by);
  const Pose2 poses[4] = {truth, {2.6, 2.0, 0.7}, {2.5, 2.0, 0.8}, {4.0, 3.0, -1.0}};
  f.filter.set_particles(poses, 4);
  f.filter.weigh(bx.data(), by.data(), n, 0.05);
  CHECK(f.filter.weight(0) > f.filter.weight(1));
  CHECK(f.filter.weight(0) > f.filter.weight(2));
  CHECK(f.filter.weight(1) > f.filter.weight(3));
  CHECK(f.filter.weight(0) + f.filter.weight(1) + f.filter.weight(2) + f.filter.weight(3) == Approx(1.0));
}

TEST_CASE("filter: a posterior in one bin resamples to min_particles, injection fills free space") {
  Fixture f;
  Rng rng(3);
  const Pose2 truth{2.5, 2.0, 0.7};
  std::vector<Pose2> poses;
  poses.push_back(truth);
  for (int i = 1; i < 5000; ++i)
    poses.push_back({0.5 + 5.0 * (i % 71) / 71.0, 0.5 + 4.0 * (i % 53) / 53.0, (i % 11) * 0.5 - 2.5});
  f.filter.set_particles(poses.data(), 5000);
  std::vector<double> bx, by;
  const int n = scan_points(f.map, truth, bx, by);
  f.filter.weigh(bx.data(), by.data(), n, 0.05);
  f.filter.compute_stats();
  REQUIRE(f.filter.stats().neff < 2.0);
  REQUIRE(f.filter.resample_if_needed(0.0, rng));
  CHECK(f.filter.size() == f.params.min_particles);
  for (int i = 0; i < f.filter.size(); ++i) {
    REQUIRE(f.filter.x(i) == truth.x);
    REQUIRE(f.filter.theta(i) == Approx(truth.theta).margin(1e-12));
  }
  CHECK(f.filter.stats().spread_xy == Approx(0.0).margin(1e-9));
  // Uniform weights: Neff equals the size, nothing to resample.
  CHECK_FALSE(f.filter.resample_if_needed(0.0, rng));

  // Concentrate again, then resample with everything injected: all new particles in free space.
  f.filter.set_particles(poses.data(), 5000);
  f.filter.weigh(bx.data(), by.data(), n, 0.05);
  f.filter.compute_stats();
  REQUIRE(f.filter.resample_if_needed(1.0, rng));
  int free = 0;
  for (int i = 0; i < f.filter.size(); ++i) free += f.field.is_free(f.filter.x(i), f.filter.y(i)) ? 1 : 0;
  CHECK(free == f.filter.size());
  CHECK(f.filter.stats().spread_xy > 1.0);
}

TEST_CASE("filter: start-area initialisation is uniform over the area with unknown heading") {
  Fixture f;
  Rng rng(4);
  f.filter.init_start_area(rng);
  REQUIRE(f.filter.size() == f.params.max_particles);
  for (int i = 0; i < f.filter.size(); ++i) {
    REQUIRE(f.filter.x(i) >= 0.8);
    REQUIRE(f.filter.x(i) <= 1.8);
    REQUIRE(f.filter.y(i) >= 0.8);
    REQUIRE(f.filter.y(i) <= 1.8);
    REQUIRE(f.filter.theta(i) >= -kPi);
    REQUIRE(f.filter.theta(i) < kPi);
  }
  // Uniform over a 1 m square: std of each coordinate 1/sqrt(12); headings spread over the circle.
  CHECK(stddev(f.filter, 0) == Approx(1.0 / std::sqrt(12.0)).epsilon(0.03));
  CHECK(stddev(f.filter, 2) == Approx(kPi / std::sqrt(3.0)).epsilon(0.03));
  CHECK(f.filter.stats().spread_theta > 2.0);
}
