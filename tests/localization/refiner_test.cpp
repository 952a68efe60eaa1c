// Scan-to-map refinement: precision from an offset start, robustness to an unknown obstacle,
// bounded corrections, and the agreement measure.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "sim_fixture.hpp"

using namespace pp;
using namespace pp::localization;

namespace {
struct Fixture {
  map::Map map = loctest::make_test_map();
  LocalizationParams params;
  LikelihoodField field{map::static_segments(map), all_door_segments(map), map.bounds, map.start_area, params};
  ScanRefiner refiner{field, params};
  std::vector<double> bx, by;

  int scan(const loctest::World& world, const Pose2& pose, double noise) {
    Rng rng(9);
    msgs::LaserScan s{};
    loctest::cast_scan(world, pose, noise, rng, s);
    bx.clear();
    by.clear();
    for (uint32_t i = 0; i < s.count; ++i) {
      if (!(s.ranges[i] > s.range_min && s.ranges[i] < s.range_max)) continue;
      const double a = s.angle_min + i * s.angle_increment;
      bx.push_back(s.ranges[i] * std::cos(a));
      by.push_back(s.ranges[i] * std::sin(a));
    }
    return static_cast<int>(bx.size());
  }
};
const Pose2 kTruth{2.5, 2.0, 0.7};
}  // namespace

TEST_CASE("refiner: converges to the true pose from 6 cm and 2 degrees off") {
  Fixture f;
  const int n = f.scan(loctest::world_from_map(f.map, true), kTruth, 0.0);
  const RefineResult r = f.refiner.refine({2.55, 1.96, 0.735}, f.bx.data(), f.by.data(), n);
  REQUIRE(r.ok);
  CHECK(std::hypot(r.pose.x - kTruth.x, r.pose.y - kTruth.y) < 1e-3);
  CHECK(std::fabs(r.pose.theta - kTruth.theta) < 1e-3);
  CHECK(r.agreement == Approx(1.0));
  CHECK(r.rms < 1e-3);
}

TEST_CASE("refiner: 1 cm range noise leaves millimetre errors") {
  Fixture f;
  const int n = f.scan(loctest::world_from_map(f.map, true), kTruth, 0.01);
  const RefineResult r = f.refiner.refine({2.45, 2.05, 0.68}, f.bx.data(), f.by.data(), n);
  REQUIRE(r.ok);
  CHECK(std::hypot(r.pose.x - kTruth.x, r.pose.y - kTruth.y) < 3e-3);
  CHECK(std::fabs(r.pose.theta - kTruth.theta) < 2e-3);
  CHECK(r.rms == Approx(0.01).epsilon(0.2));
}

TEST_CASE("refiner: an unknown obstacle lowers the agreement but does not pull the pose") {
  Fixture f;
  loctest::World w = loctest::world_from_map(f.map, true);
  loctest::add_box(w, 3.3, 2.5, 3.9, 3.3);  // ahead of the robot
  const int n = f.scan(w, kTruth, 0.01);
  const RefineResult r = f.refiner.refine({2.54, 1.97, 0.72}, f.bx.data(), f.by.data(), n);
  REQUIRE(r.ok);
  CHECK(std::hypot(r.pose.x - kTruth.x, r.pose.y - kTruth.y) < 3e-3);
  CHECK(std::fabs(r.pose.theta - kTruth.theta) < 2e-3);
  CHECK(r.agreement < 0.95);
  CHECK(r.agreement > 0.6);
}

TEST_CASE("refiner: agreement is low at a wrong pose, and big corrections are refused") {
  Fixture f;
  const int n = f.scan(loctest::world_from_map(f.map, true), kTruth, 0.0);
  CHECK(f.refiner.agreement(kTruth, f.bx.data(), f.by.data(), n) == Approx(1.0));
  CHECK(f.refiner.agreement({2.5, 2.0, 1.2}, f.bx.data(), f.by.data(), n) < 0.3);
  const Pose2 far{3.5, 2.6, 0.7};
  const RefineResult r = f.refiner.refine(far, f.bx.data(), f.by.data(), n);
  CHECK(std::hypot(r.pose.x - far.x, r.pose.y - far.y) <= f.params.refine_max_correction);
  CHECK(r.agreement < 0.6);
}
