// Likelihood field: exact distances near segments (doors included), the distance transform
// beyond, the free space, and the wall-crossing walk used for the see-through check.
#include <catch2/catch.hpp>
#include <cmath>

#include "sim_fixture.hpp"

using namespace pp;
using namespace pp::localization;

namespace {
struct Fixture {
  map::Map map = loctest::make_test_map();
  LocalizationParams params;
  LikelihoodField field{map::static_segments(map), all_door_segments(map), map.bounds, map.start_area, params};
};
}  // namespace

TEST_CASE("field: exact distances within the band, doors counted as possibly closed") {
  Fixture f;
  double d;
  Vec2 q;
  REQUIRE(f.field.exact_distance({1.0, 0.3}, d, q));
  CHECK(d == Approx(0.3).margin(1e-12));
  CHECK(q.x == Approx(1.0).margin(1e-12));
  CHECK(q.y == Approx(0.0).margin(1e-12));
  REQUIRE(f.field.exact_distance({4.0, 4.9}, d, q));
  CHECK(d == Approx(0.1).margin(1e-12));
  // In front of the door: 0.17 m to the door's outline, 0.447 m to the nearest static wall end.
  REQUIRE(f.field.exact_distance({5.8, 1.4}, d, q));
  CHECK(d == Approx(0.17).margin(1e-12));
  const int c = f.field.cell(1.0, 0.3);
  REQUIRE(c >= 0);
  CHECK(std::abs(static_cast<int>(f.field.distance_mm(c)) - 300) <= 15);
}

TEST_CASE("field: beyond the band the distance transform gives the far distances") {
  Fixture f;
  double d;
  Vec2 q;
  CHECK_FALSE(f.field.exact_distance({2.5, 2.5}, d, q));
  const int c = f.field.cell(2.5, 2.5);
  REQUIRE(c >= 0);
  CHECK(f.field.distance_mm(c) >= 2450);
  CHECK(f.field.distance_mm(c) <= 2550);
  CHECK(f.field.cell(-5.0, 0.0) == -1);
  CHECK(f.field.cell(0.0, 100.0) == -1);
}

TEST_CASE("field: free space is reachable from the start area and clear of static walls") {
  Fixture f;
  CHECK(f.field.is_free(1.3, 1.3));         // start area
  CHECK(f.field.is_free(2.0, 7.0));         // upper arm
  CHECK(f.field.is_free(6.6, 1.8));         // closet: behind the door, which may be open
  CHECK_FALSE(f.field.is_free(0.25, 4.9));  // inside cabinet 0
  CHECK_FALSE(f.field.is_free(-0.5, 3.0));  // outside the building
  CHECK_FALSE(f.field.is_free(5.0, 6.0));   // outside, beside the upper arm
  CHECK_FALSE(f.field.is_free(1.0, 0.05));  // closer than free_clearance to a wall
  // Every free cell is at least free_clearance from the static walls (cells are 2 cm).
  const auto statics = map::static_segments(f.map);
  for (size_t i = 0; i < f.field.free_cells().size(); i += 97) {
    const Vec2 p = f.field.cell_corner(f.field.free_cells()[i]) + Vec2{0.01, 0.01};
    double best = 1e9;
    for (const Segment& s : statics) best = std::min(best, distance(p, s));
    REQUIRE(best >= f.params.free_clearance - 0.02);
  }
}

TEST_CASE("field: a ray cannot slip through a wall, and may pass a doorway") {
  Fixture f;
  CHECK(f.field.crosses_wall({1.0, 1.0}, {1.0, -0.5}));
  CHECK_FALSE(f.field.crosses_wall({1.0, 1.0}, {5.0, 1.0}));
  CHECK_FALSE(f.field.crosses_wall({5.5, 1.4}, {6.5, 1.4}));  // through the door (not static)
  CHECK(f.field.crosses_wall({5.7, 0.2}, {6.3, 0.8}));        // 45 degrees through x = 6
  int crossing = 0;
  for (int k = 0; k < 200; ++k) {
    // Fan of rays from (3, 0.5) through the bottom wall at every angle from 200 to 340 degrees.
    const double a = (200.0 + 140.0 * k / 199.0) * kPi / 180.0;
    if (f.field.crosses_wall({3.0, 0.5}, {3.0 + 1.5 * std::cos(a), 0.5 + 1.5 * std::sin(a)})) ++crossing;
  }
  CHECK(crossing == 200);
}
