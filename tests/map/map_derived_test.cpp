// Derived cabinet data (centre, front, outward, visit target and square) and the solid segments.
#include <catch2/catch.hpp>
#include <cmath>

#include "map/map.hpp"

using pp::Vec2;
using pp::map::Polygon;

namespace {

const char* kRoom = R"({
  "points": [
    {"x": 0.0, "y": 0.0}, {"x": 4.0, "y": 0.0}, {"x": 4.0, "y": 3.0}, {"x": 0.0, "y": 3.0},
    {"x": 3.6, "y": 1.0}, {"x": 4.0, "y": 1.0}, {"x": 4.0, "y": 1.4}, {"x": 3.6, "y": 1.4},
    {"x": 1.0, "y": 2.9}, {"x": 1.8, "y": 2.9}, {"x": 1.8, "y": 3.0}, {"x": 1.0, "y": 3.0}
  ],
  "walls": [[0, 1], [1, 2], [2, 3], [3, 0]],
  "cabinets": [ [[7, 4], [4, 5], [5, 6], [6, 7]] ],
  "doors": [ [[8, 9], [9, 10], [10, 11], [11, 8]] ]
})";

Polygon polygon(std::initializer_list<Vec2> pts) {
  Polygon p;
  const std::vector<Vec2> v(pts);
  for (std::size_t i = 0; i < v.size(); ++i) p.sides.push_back({v[i], v[(i + 1) % v.size()]});
  return p;
}

}  // namespace

TEST_CASE("cabinet facing -x: centre, front, outward, target", "[map]") {
  const auto m = pp::map::parse_map(kRoom, "room.json");
  REQUIRE(m.ok());
  const auto& c = m->cabinets[0];
  CHECK(c.index == 0);
  CHECK(c.centre.x == Approx(3.8).margin(1e-12));
  CHECK(c.centre.y == Approx(1.2).margin(1e-12));
  CHECK(c.front_mid.x == Approx(3.6).margin(1e-12));
  CHECK(c.front_mid.y == Approx(1.2).margin(1e-12));
  CHECK(c.outward.x == Approx(-1.0).margin(1e-12));
  CHECK(c.outward.y == Approx(0.0).margin(1e-12));
  CHECK(c.front_length == Approx(0.4).margin(1e-12));
  CHECK(c.target.x == Approx(3.4).margin(1e-12));
  CHECK(c.target.y == Approx(1.2).margin(1e-12));
  CHECK(std::abs(c.target.theta) == Approx(0.0).margin(1e-12));
}

TEST_CASE("visit square membership, boundaries inclusive", "[map]") {
  const auto m = pp::map::parse_map(kRoom, "room.json");
  REQUIRE(m.ok());
  const auto& c = m->cabinets[0];
  CHECK(pp::map::in_visit_square(c, {3.4, 1.2}));
  CHECK(pp::map::in_visit_square(c, {3.25, 1.05}));
  CHECK(pp::map::in_visit_square(c, {3.6, 1.2}));         // on the front
  CHECK(pp::map::in_visit_square(c, {3.2, 1.0}));         // far corner
  CHECK_FALSE(pp::map::in_visit_square(c, {3.19, 1.2}));  // too far out
  CHECK_FALSE(pp::map::in_visit_square(c, {3.4, 1.41}));  // beside
  CHECK_FALSE(pp::map::in_visit_square(c, {3.4, 0.99}));
  CHECK_FALSE(pp::map::in_visit_square(c, {3.61, 1.2}));  // inside the cabinet
  const auto sq = pp::map::visit_square(c);
  REQUIRE(sq.size() == 4);
  CHECK(sq[0].x == 3.6);
  CHECK(sq[0].y == 1.4);
  CHECK(sq[2].x == Approx(3.2).margin(1e-12));
  CHECK(sq[2].y == Approx(1.0).margin(1e-12));
}

TEST_CASE("outward does not depend on the polygon's direction", "[map]") {
  // A unit square at (1..2, 1..2) turned by 30 degrees about its centre; front = first side.
  const double a = 30.0 * pp::kPi / 180.0;
  const Vec2 centre{1.5, 1.5};
  auto corner = [&](double x, double y) { return centre + pp::rotate({x, y}, a); };
  // Counter-clockwise, front on the local +x side (outward = +x turned by 30 degrees).
  const auto ccw =
      pp::map::make_cabinet(2, polygon({corner(0.5, -0.5), corner(0.5, 0.5), corner(-0.5, 0.5), corner(-0.5, -0.5)}));
  // Clockwise, same front.
  const auto cw =
      pp::map::make_cabinet(2, polygon({corner(0.5, 0.5), corner(0.5, -0.5), corner(-0.5, -0.5), corner(-0.5, 0.5)}));
  for (const auto* c : {&ccw, &cw}) {
    CHECK(c->index == 2);
    CHECK(c->outward.x == Approx(std::cos(a)).margin(1e-12));
    CHECK(c->outward.y == Approx(std::sin(a)).margin(1e-12));
    CHECK(c->front_length == Approx(1.0).margin(1e-12));
    // Target: 1.0 m from the centre along outward (0.5 to the front, 0.5 into the square).
    CHECK(c->target.x == Approx(1.5 + std::cos(a)).margin(1e-12));
    CHECK(c->target.y == Approx(1.5 + std::sin(a)).margin(1e-12));
    CHECK(c->target.theta == Approx(a - pp::kPi).margin(1e-12));
    CHECK(pp::map::in_visit_square(*c, {c->target.x, c->target.y}));
  }
  CHECK(pp::map::signed_area(polygon({corner(0.5, -0.5), corner(0.5, 0.5), corner(-0.5, 0.5), corner(-0.5, -0.5)})) ==
        Approx(1.0).margin(1e-12));
}

TEST_CASE("a slanted cabinet's square stands on its front", "[map]") {
  // A parallelogram with its front from (0.4,0) to (0,0): centre->front_mid points down and to
  // the left, but the square is built on the front's normal, straight down.
  const auto c = pp::map::make_cabinet(0, polygon({{0.4, 0.0}, {0.0, 0.0}, {0.3, 0.5}, {0.7, 0.5}}));
  CHECK(c.centre.x == Approx(0.35).margin(1e-12));
  CHECK(c.outward.x == Approx(0.0).margin(1e-12));
  CHECK(c.outward.y == Approx(-1.0).margin(1e-12));
  CHECK(c.target.x == Approx(0.2).margin(1e-12));
  CHECK(c.target.y == Approx(-0.2).margin(1e-12));
  CHECK(c.target.theta == Approx(pp::kPi / 2).margin(1e-12));
}

TEST_CASE("static segments are walls and cabinet sides with doors apart", "[map]") {
  const auto m = pp::map::parse_map(kRoom, "room.json");
  REQUIRE(m.ok());
  const auto s = pp::map::static_segments(*m);
  REQUIRE(s.size() == 8);
  CHECK(s[4].a.x == 3.6);
  CHECK(s[4].a.y == 1.4);
  CHECK(pp::map::door_segments(*m, 0).size() == 4);
  CHECK(pp::map::door_segments(*m, 0)[1].a.x == 1.8);
  CHECK(pp::map::door_segments(*m, 1).empty());
  CHECK(pp::map::door_segments(*m, -1).empty());
}
