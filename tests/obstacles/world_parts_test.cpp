// The world model's parts: distance field, clustering, door geometry, the constant-velocity filter.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "obstacles/clustering.hpp"
#include "obstacles/cv_filter.hpp"
#include "obstacles/distance_grid.hpp"
#include "obstacles/door_monitor.hpp"

using namespace pp;
using namespace pp::obstacles;

TEST_CASE("the distance field matches exact segment distances within the cap", "[grid]") {
  const std::vector<Segment> segs{{{0, 0}, {4, 0}}, {{4, 0}, {4, 3}}, {{1, 1}, {2, 2}}};
  const double res = 0.025, cap = 0.15;
  const DistanceGrid grid(segs, {-0.5, -0.5}, {4.5, 3.5}, res, cap);
  int checked = 0;
  for (double x = -0.3; x < 4.3; x += 0.0371) {
    for (double y = -0.3; y < 3.3; y += 0.0293) {
      double exact = cap;
      for (const Segment& s : segs) exact = std::fmin(exact, distance(Vec2{x, y}, s));
      const double d = grid.distance({x, y});
      // Bilinear over a 1-Lipschitz function: within half a cell diagonal of the truth.
      REQUIRE(std::fabs(d - exact) <= res * 0.7072 + 1e-6);
      ++checked;
    }
  }
  CHECK(checked > 10000);
  bool inside = true;
  CHECK(grid.distance({10.0, 1.0}, &inside) == cap);
  CHECK_FALSE(inside);
  CHECK(grid.contains({0.0, 0.0}));
  CHECK_FALSE(grid.contains({-0.6, 0.0}));
}

TEST_CASE("points cluster along the scan order at gaps", "[cluster]") {
  std::vector<Vec2> pts;
  for (int i = 0; i < 5; ++i) pts.push_back({1.0, 0.05 * i});       // cluster A: 5 points
  for (int i = 0; i < 2; ++i) pts.push_back({2.0, 0.05 * i});       // 2 points: too few
  for (int i = 0; i < 4; ++i) pts.push_back({3.0 + 0.1 * i, 1.0});  // cluster B: 4 points, 0.1 apart
  Clusters out;
  cluster_points(pts.data(), static_cast<uint32_t>(pts.size()), {0, 0}, 0.15, 3, out);
  REQUIRE(out.count == 2);
  CHECK(out.items[0].first == 0);
  CHECK(out.items[0].count == 5);
  CHECK(out.items[0].min_y == Approx(0.0));
  CHECK(out.items[0].max_y == Approx(0.2));
  CHECK(out.items[0].nearest == Approx(1.0));
  CHECK(out.items[1].first == 7);
  CHECK(out.items[1].count == 4);
  CHECK(out.items[1].extent_x() == Approx(0.3));
  CHECK(out.items[1].box_centre().x == Approx(3.15));
  // A smaller gap threshold splits cluster B into singles, all too small.
  cluster_points(pts.data(), static_cast<uint32_t>(pts.size()), {0, 0}, 0.08, 3, out);
  CHECK(out.count == 1);
}

TEST_CASE("door geometry: the doorway runs along the door's long side", "[doors]") {
  // A door 1 m wide and 0.1 m thick across a gap in the wall x = 6.
  const std::vector<Segment> outline{
      {{5.95, 1.5}, {6.05, 1.5}}, {{6.05, 1.5}, {6.05, 2.5}}, {{6.05, 2.5}, {5.95, 2.5}}, {{5.95, 2.5}, {5.95, 1.5}}};
  const DoorGeometry g = make_door_geometry(outline, 0.05);
  CHECK(g.centre.x == Approx(6.0));
  CHECK(g.centre.y == Approx(2.0));
  CHECK(g.half_thickness == Approx(0.05));
  CHECK(g.doorway.a.x == Approx(6.0));
  CHECK(g.doorway.b.x == Approx(6.0));
  CHECK(std::fmin(g.doorway.a.y, g.doorway.b.y) == Approx(1.55));
  CHECK(std::fmax(g.doorway.a.y, g.doorway.b.y) == Approx(2.45));
  CHECK(inside_polygon(outline, {6.0, 2.0}));
  CHECK_FALSE(inside_polygon(outline, {6.1, 2.0}));
  CHECK(segments_cross({5, 2}, {7, 2}, g.doorway.a, g.doorway.b));
  CHECK_FALSE(segments_cross({5, 3}, {7, 3}, g.doorway.a, g.doorway.b));
}

TEST_CASE("the constant-velocity filter converges to a constant velocity", "[filter]") {
  CvFilter f;
  f.init(0.0, 0.03 * 0.03, 1.0);
  const double dt = 1.0 / 30.0;
  for (int i = 1; i <= 90; ++i) {
    f.predict(dt, 1.0);
    f.update(0.5 * dt * i, 0.03 * 0.03);
  }
  CHECK(f.v == Approx(0.5).margin(0.01));
  CHECK(f.p == Approx(1.5).margin(0.005));
  CHECK(f.pvv > 0.0);
  CHECK(f.ppp > 0.0);
  // predict with dt <= 0 changes nothing.
  const CvFilter before = f;
  f.predict(0.0, 1.0);
  CHECK(f.p == before.p);
  CHECK(f.ppp == before.ppp);
}
