// Footprint sweep geometry against hand-derived values: rectangle distances, translation toward a point,
// rotation next to a wall (the rectangle, not a circle), arcs, and the escape rule (away / along allowed).
#include "safety/footprint_sweep.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using namespace pp;
using namespace pp::safety;
using Catch::Matchers::WithinAbs;

namespace {

const Footprint kFp{};  // x [-0.1, 0.1], y [-0.2, 0.2]
constexpr double kMargin = 0.05;
constexpr double kRes = 0.002;

// Travel until a single point comes within `margin` of the footprint, from the origin.
double travel_to(Vec2 p, const Twist& t, double u_max, double margin = kMargin) {
  const double thr = margin;
  return safe_travel(kFp, {}, t, u_max, &p, &thr, 1, kRes);
}

std::vector<Vec2> wall_x(double x, double y0, double y1, double step = 0.001) {
  std::vector<Vec2> pts;
  for (double y = y0; y <= y1 + 1e-12; y += step) pts.push_back({x, y});
  return pts;
}
std::vector<Vec2> wall_y(double y, double x0, double x1, double step = 0.001) {
  std::vector<Vec2> pts;
  for (double x = x0; x <= x1 + 1e-12; x += step) pts.push_back({x, y});
  return pts;
}

SafeScale scale_of(const std::vector<Vec2>& pts, const Twist& t, const StopModel& stop, const Pose2& start = {}) {
  std::vector<Vec2> sp(pts.size());
  std::vector<double> st(pts.size());
  return largest_safe_scale(kFp, start, t, stop, kMargin, pts.data(), pts.size(), kRes,
                            SweepScratch{sp.data(), st.data(), pts.size()});
}

}  // namespace

TEST_CASE("signed distance from the footprint rectangle to points", "[safety][geometry]") {
  CHECK_THAT(signed_distance(kFp, {0.3, 0.0}), WithinAbs(0.2, 1e-12));                   // ahead of the front edge
  CHECK_THAT(signed_distance(kFp, {0.0, -0.5}), WithinAbs(0.3, 1e-12));                  // right side
  CHECK_THAT(signed_distance(kFp, {-0.13, 0.1}), WithinAbs(0.03, 1e-12));                // behind
  CHECK_THAT(signed_distance(kFp, {0.2, 0.3}), WithinAbs(std::sqrt(0.02), 1e-12));       // front-left corner
  CHECK_THAT(signed_distance(kFp, {-0.15, -0.25}), WithinAbs(std::sqrt(0.005), 1e-12));  // rear-right corner
  CHECK_THAT(signed_distance(kFp, {0.1, 0.0}), WithinAbs(0.0, 1e-12));                   // on the edge
  CHECK_THAT(signed_distance(kFp, {0.1, 0.2}), WithinAbs(0.0, 1e-12));                   // on the corner
  CHECK_THAT(signed_distance(kFp, {0.0, 0.0}), WithinAbs(-0.1, 1e-12));                  // centre: nearest edge is x
  CHECK_THAT(signed_distance(kFp, {0.05, 0.17}), WithinAbs(-0.03, 1e-12));  // inside, nearest the left edge
  CHECK_THAT(circumradius(kFp), WithinAbs(std::sqrt(0.05), 1e-12));
  const Vec2 pts[] = {{0.3, 0.0}, {0.0, 0.23}, {-0.5, -0.5}};
  CHECK_THAT(footprint_clearance(kFp, {}, pts, 3), WithinAbs(0.03, 1e-12));
  // The same points seen from a pose turned by +90 degrees: the 0.3 m point is now on the right side.
  CHECK_THAT(footprint_clearance(kFp, {0.0, 0.0, kPi / 2}, pts, 1), WithinAbs(0.1, 1e-12));
}

TEST_CASE("constant-twist poses follow the exact arc", "[safety][geometry]") {
  const Pose2 straight = pose_after({0.5, -0.2, 0.0}, 2.0);
  CHECK_THAT(straight.x, WithinAbs(1.0, 1e-12));
  CHECK_THAT(straight.y, WithinAbs(-0.4, 1e-12));
  // Quarter circle of radius 1 (v = 1, w = 1): from (0,0) heading x to (1,1) heading y.
  const Pose2 arc = pose_after({1.0, 0.0, 1.0}, kPi / 2);
  CHECK_THAT(arc.x, WithinAbs(1.0, 1e-12));
  CHECK_THAT(arc.y, WithinAbs(1.0, 1e-12));
  CHECK_THAT(arc.theta, WithinAbs(kPi / 2, 1e-12));
  const Pose2 tiny = pose_after({1.0, 0.0, 1e-9}, 1.0);  // series branch agrees with the straight line
  CHECK_THAT(tiny.x, WithinAbs(1.0, 1e-12));
  CHECK_THAT(tiny.y, WithinAbs(0.5e-9, 1e-15));
}

TEST_CASE("pure translation toward a point stops exactly at the margin", "[safety][geometry]") {
  // Forward: the front edge (x = 0.1) may advance to 0.45, 5 cm before the point.
  CHECK_THAT(travel_to({0.5, 0.0}, {1.0, 0.0, 0.0}, 1.0), WithinAbs(0.35, 1e-6));
  // Sideways to the right: the right edge (y = -0.2) may reach -0.55.
  CHECK_THAT(travel_to({0.0, -0.6}, {0.0, -1.0, 0.0}, 1.0), WithinAbs(0.35, 1e-6));
  // Diagonal at 45 degrees toward (0.5, 0.5): the point ends up in front of the front edge (its y inside the
  // rectangle's span), so the front edge limits at x = 0.45, after 0.35 along each axis = 0.35*sqrt(2) of travel.
  const double r = 1.0 / std::sqrt(2.0);
  CHECK_THAT(travel_to({0.5, 0.5}, {r, r, 0.0}, 1.0), WithinAbs(0.35 * std::sqrt(2.0), 1e-6));
  // Toward the front-left corner region only: the corner (0.1, 0.2) moves along x to within 5 cm of (0.4, 0.24):
  // (0.4 - 0.1 - u)^2 + 0.04^2 = 0.05^2 -> u = 0.3 - 0.03 = 0.27.
  CHECK_THAT(travel_to({0.4, 0.24}, {1.0, 0.0, 0.0}, 1.0), WithinAbs(0.27, 1e-6));
  // A point that is passed, not approached, never stops the sweep.
  CHECK(travel_to({0.5, 0.3}, {1.0, 0.0, 0.0}, 1.0) == 1.0);
  // Speed scales the parameter: twice as fast, half the time.
  CHECK_THAT(travel_to({0.5, 0.0}, {2.0, 0.0, 0.0}, 1.0), WithinAbs(0.175, 1e-6));
}

TEST_CASE("stop travel and the largest safe scale for translation", "[safety][geometry]") {
  const StopModel stop{0.1, 1.0, 3.0};
  const Twist v{0.5, 0.0, 0.0};
  CHECK_THAT(stop_travel(v, 1.0, stop), WithinAbs(0.1 + 0.25, 1e-12));  // 0.1 s reaction, 0.5 s braking / 2
  // Point 0.3 ahead: 0.15 m of free travel. s solves 0.5 s * 0.1 + (0.5 s)^2 / 2 = 0.15.
  const double expected = (-0.1 + std::sqrt(0.01 + 0.3)) / 0.5;
  const SafeScale s = scale_of({{0.3, 0.0}}, v, stop);
  CHECK_THAT(s.scale, WithinAbs(expected, 1e-5));
  CHECK_THAT(s.clearance, WithinAbs(0.2, 1e-12));
  const double speed = 0.5 * s.scale;
  CHECK_THAT(speed * 0.1 + speed * speed / 2.0, WithinAbs(0.15, 1e-5));
  // Far away: full command. Already at the margin: stop.
  CHECK(scale_of({{1.0, 0.0}}, v, stop).scale == 1.0);
  CHECK(scale_of({{0.15, 0.0}}, v, stop).scale == 0.0);
  CHECK_THAT(scale_for_travel(v, stop_travel(v, 0.4, stop), stop), WithinAbs(0.4, 1e-12));
  // Zero twist: nothing to limit.
  CHECK(scale_of({{0.12, 0.0}}, {}, stop).scale == 1.0);
}

TEST_CASE("rotation next to a wall is judged with the rectangle's corners", "[safety][geometry]") {
  // Wall in front at x = 0.2 (10 cm from the front edge). A circle of radius sqrt(0.05) = 0.2236 would
  // already overlap it; the rectangle may turn until its x extent 0.1 cos(th) + 0.2 sin(th) reaches 0.15.
  const auto front = wall_x(0.2, -1.0, 1.0);
  std::vector<double> thr(front.size(), kMargin);
  const double phi = std::atan2(0.2, 0.1);
  const double th_front = phi - std::acos(0.15 / std::sqrt(0.05));
  CHECK_THAT(safe_travel(kFp, {}, {0.0, 0.0, 1.0}, 1.0, front.data(), thr.data(), front.size(), kRes),
             WithinAbs(th_front, 1e-4));
  CHECK_THAT(safe_travel(kFp, {}, {0.0, 0.0, -1.2}, 1.0, front.data(), thr.data(), front.size(), kRes),
             WithinAbs(th_front / 1.2, 1e-4));  // symmetric, and time scales with the rate
  // Wall on the left at y = 0.26 (6 cm): the y extent 0.2 cos(th) + 0.1 sin(th) may grow to 0.21.
  const auto side = wall_y(0.26, -1.0, 1.0);
  thr.assign(side.size(), kMargin);
  const double th_side = std::atan2(0.1, 0.2) - std::acos(0.21 / std::sqrt(0.05));
  CHECK_THAT(safe_travel(kFp, {}, {0.0, 0.0, 1.0}, 1.0, side.data(), thr.data(), side.size(), kRes),
             WithinAbs(th_side, 1e-4));
  // Wall on the left at 0.3: the whole rotation keeps 0.3 - 0.2236 > 5 cm, so any turn is allowed.
  const auto clear_side = wall_y(0.3, -1.0, 1.0);
  thr.assign(clear_side.size(), kMargin);
  CHECK(safe_travel(kFp, {}, {0.0, 0.0, 1.0}, 2 * kPi, clear_side.data(), thr.data(), clear_side.size(), kRes) ==
        2 * kPi);
  // With the scale: braking from 1.2 rad/s at 2 rad/s^2 turns 1.2^2 / 4 = 0.36 rad > th_front, so the turn
  // rate is cut to w with w^2 / 4 = th_front (no reaction time here).
  const SafeScale s = scale_of(front, {0.0, 0.0, 1.2}, StopModel{0.0, 1.0, 2.0});
  CHECK_THAT(1.2 * s.scale, WithinAbs(std::sqrt(4.0 * th_front), 1e-4));
  CHECK(scale_of(front, {0.0, 0.0, 1.2}, StopModel{0.0, 1.0, 6.0}).scale == 1.0);  // 0.12 rad < th_front
}

TEST_CASE("translation and rotation together sweep an arc around the instantaneous centre", "[safety][geometry]") {
  // Twist (0.1, 0, 0.5): the robot turns about c = (0, 0.2). A point on a circle of radius rho = 0.45 about c
  // reaches 5 cm from the corner (0.1, -0.2) (radius r_c = sqrt(0.17) about c) at angle gamma past the corner's
  // ray, by the law of cosines.
  const Vec2 c{0.0, 0.2};
  const double rho = 0.45, r_c = std::sqrt(0.17);
  const double psi_c = std::atan2(-0.4, 0.1);
  const double psi0 = psi_c + 0.5;
  const Vec2 p{c.x + rho * std::cos(psi0), c.y + rho * std::sin(psi0)};
  const double gamma = std::acos((rho * rho + r_c * r_c - kMargin * kMargin) / (2.0 * rho * r_c));
  const double psi_hit = psi_c + gamma;
  // The contact is with the corner itself (the point is in the corner's region x > 0.1, y < -0.2).
  REQUIRE(c.x + rho * std::cos(psi_hit) > 0.1);
  REQUIRE(c.y + rho * std::sin(psi_hit) < -0.2);
  const double expected_u = (psi0 - psi_hit) / 0.5;  // the point turns back at w = 0.5 in the robot frame
  CHECK_THAT(travel_to(p, {0.1, 0.0, 0.5}, 5.0), WithinAbs(expected_u, 1e-4));
  // Turning the other way the point moves off, never closer than its start: the whole sweep is clear.
  CHECK(travel_to(p, {-0.1, 0.0, -0.5}, 1.0) == 1.0);
}

TEST_CASE("escape rule: away and along are allowed inside the margin, toward is not", "[safety][geometry]") {
  const StopModel stop{0.05, 1.0, 3.0};
  // A point 3 cm ahead of the front edge.
  const std::vector<Vec2> near{{0.13, 0.0}};
  std::vector<double> thr(1);
  CHECK_THAT(escape_thresholds(kFp, {}, kMargin, near.data(), 1, thr.data()), WithinAbs(0.03, 1e-12));
  CHECK(scale_of(near, {-0.5, 0.0, 0.0}, stop).scale == 1.0);  // backing away
  CHECK(scale_of(near, {0.0, 0.3, 0.0}, stop).scale == 1.0);   // sliding along the front edge, clearance stays
  CHECK(scale_of(near, {0.5, 0.0, 0.0}, stop).scale < 1e-6);   // toward: stop
  // Turning swings the front edge into it (at second order only, so the 1e-9 m rounding slack lets through
  // a crawl that the monitor's min_scale of 0.01 turns into a stop).
  CHECK(scale_of(near, {0.0, 0.0, 1.0}, stop).scale < 0.01);
  // A wall 3 cm to the left: driving along it keeps exactly 3 cm (allowed), drifting into it does not,
  // leaving it is allowed.
  const auto wall = wall_y(0.23, -2.0, 2.0, 0.01);
  CHECK(scale_of(wall, {0.5, 0.0, 0.0}, stop).scale == 1.0);
  CHECK(scale_of(wall, {-0.2, 0.0, 0.0}, stop).scale == 1.0);
  CHECK(scale_of(wall, {0.5, 0.05, 0.0}, stop).scale < 1e-6);
  CHECK(scale_of(wall, {0.0, -0.3, 0.0}, stop).scale == 1.0);
  // Driving along that wall toward a box ahead: the box may come no closer than the wall already is (3 cm).
  auto with_box = wall;
  with_box.push_back({0.4, 0.0});
  const SafeScale box = scale_of(with_box, {0.5, 0.0, 0.0}, stop);
  // Free travel to the box: 0.4 - 0.1 - 0.03 = 0.27 m; 0.5 m/s stops in 0.025 + 0.125 = 0.15 m: full speed.
  CHECK(box.scale == 1.0);
  CHECK_THAT(box.clearance, WithinAbs(0.03, 1e-12));
  // Box at 0.25: 0.12 m of travel, so 0.5 s * 0.05 + (0.5 s)^2 / 2 = 0.12.
  with_box.back() = {0.25, 0.0};
  CHECK_THAT(scale_of(with_box, {0.5, 0.0, 0.0}, stop).scale,
             WithinAbs((-0.025 + std::sqrt(0.025 * 0.025 + 0.5 * 0.12)) / 0.25, 1e-5));
  // A point already inside the footprint (contact) may not get deeper, but moving off it is allowed.
  const std::vector<Vec2> inside{{0.09, 0.0}};
  CHECK(scale_of(inside, {-0.3, 0.0, 0.0}, stop).scale == 1.0);
  CHECK(scale_of(inside, {0.3, 0.0, 0.0}, stop).scale < 1e-6);
}

TEST_CASE("points beyond the reach of the sweep are ignored, and a short scratch fails safe", "[safety][geometry]") {
  const StopModel stop{0.05, 1.0, 3.0};
  const std::vector<Vec2> pts{{3.0, 0.0}, {0.0, -3.0}};
  CHECK(scale_of(pts, {0.5, 0.0, 1.2}, stop).scale == 1.0);
  std::vector<Vec2> sp(1);
  std::vector<double> st(1);
  const SafeScale s = largest_safe_scale(kFp, {}, {0.5, 0.0, 0.0}, stop, kMargin, pts.data(), 2, kRes,
                                         SweepScratch{sp.data(), st.data(), 1});
  CHECK(s.scale == 0.0);
  // From a start pose other than the origin (scan taken earlier, robot moved 0.1 m forward since).
  const std::vector<Vec2> ahead{{0.5, 0.0}};
  const Pose2 moved{0.1, 0.0, 0.0};
  std::vector<double> thr(1, kMargin);
  CHECK_THAT(safe_travel(kFp, moved, {1.0, 0.0, 0.0}, 1.0, ahead.data(), thr.data(), 1, kRes), WithinAbs(0.25, 1e-6));
}
