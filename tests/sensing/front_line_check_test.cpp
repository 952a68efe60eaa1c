// front_line_check: a line straight ahead, perpendicular, close enough, wide enough.
#include "sensing/front_line_check.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "sensing/line_extractor.hpp"
#include "sensing/scan_interpreter.hpp"
#include "synthetic_scan.hpp"

using namespace pp;
using namespace pp::sensing;

namespace {

// A line through the two points, in the extractor's (r >= 0, alpha) form.
Line make_line(Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  Vec2 n{-d.y / norm(d), d.x / norm(d)};
  double r = dot(n, a);
  if (r < 0.0) {
    r = -r;
    n = -1.0 * n;
  }
  Line l;
  l.r = r;
  l.alpha = std::atan2(n.y, n.x);
  l.a = a;
  l.b = b;
  l.points = 50;
  return l;
}

Lines lines_of(const std::vector<Line>& v) {
  Lines out;
  for (const Line& l : v) out.items[out.count++] = l;
  return out;
}

}  // namespace

TEST_CASE("a perpendicular line straight ahead within the distance is found", "[front]") {
  const Lines lines = lines_of({make_line({1.0, 2.0}, {3.0, 2.0}), make_line({0.5, -0.3}, {0.5, 0.3})});
  const FrontLine f = front_line_check(lines, 0.6, 0.1);
  REQUIRE(f.found);
  CHECK(f.index == 1);
  CHECK(f.distance == Approx(0.5).margin(1e-12));
  CHECK(f.angle_error == Approx(0.0).margin(1e-12));
}

TEST_CASE("too far, turned, beside the axis or too narrow is not a front line", "[front]") {
  // Too far.
  CHECK_FALSE(front_line_check(lines_of({make_line({1.0, -0.3}, {1.0, 0.3})}), 0.6, 0.1).found);
  CHECK(front_line_check(lines_of({make_line({1.0, -0.3}, {1.0, 0.3})}), 1.1, 0.1).found);
  // Turned by 0.3 rad about its crossing with the x axis at 0.5 m.
  const Vec2 t{-std::sin(0.3), std::cos(0.3)};
  const Line turned = make_line(Vec2{0.5, 0.0} - 0.3 * t, Vec2{0.5, 0.0} + 0.3 * t);
  CHECK_FALSE(front_line_check(lines_of({turned}), 0.6, 0.1).found);
  const FrontLine loose = front_line_check(lines_of({turned}), 0.6, 0.35);
  REQUIRE(loose.found);
  CHECK(loose.angle_error == Approx(0.3).margin(1e-12));
  CHECK(loose.distance == Approx(0.5).margin(1e-12));
  // Perpendicular and close, but entirely to the left of the x axis.
  CHECK_FALSE(front_line_check(lines_of({make_line({0.5, 0.1}, {0.5, 0.8})}), 0.6, 0.1).found);
  // Crossing the axis, but only 0.1 m to the right: too narrow for a 0.2 m half width.
  const Lines off_centre = lines_of({make_line({0.5, -0.1}, {0.5, 0.5})});
  CHECK(front_line_check(off_centre, 0.6, 0.1, 0.0).found);
  CHECK_FALSE(front_line_check(off_centre, 0.6, 0.1, 0.2).found);
  CHECK(front_line_check(lines_of({make_line({0.5, -0.25}, {0.5, 0.25})}), 0.6, 0.1, 0.2).found);
  // A line behind the robot has its normal pointing backwards.
  CHECK_FALSE(front_line_check(lines_of({make_line({-0.5, -0.3}, {-0.5, 0.3})}), 0.6, 0.1).found);
  CHECK_FALSE(front_line_check(Lines{}, 0.6, 0.1).found);
}

TEST_CASE("the nearest of several front lines is reported", "[front]") {
  const Lines lines = lines_of({make_line({0.9, -0.5}, {0.9, 0.5}), make_line({0.4, -0.2}, {0.4, 0.2})});
  const FrontLine f = front_line_check(lines, 1.0, 0.1);
  REQUIRE(f.found);
  CHECK(f.index == 1);
  CHECK(f.distance == Approx(0.4).margin(1e-12));
}

TEST_CASE("facing a cabinet front in a synthetic scan is confirmed", "[front]") {
  // A 0.4 x 0.4 cabinet whose front is 0.35 m ahead, seen with +-1 cm noise.
  const std::vector<Segment> cabinet = test::box({0.55, 0.0}, 0.4, 0.4);
  auto check_from = [&](const Pose2& robot) {
    test::Noise rng(7);
    const auto scan = std::make_unique<msgs::LaserScan>(test::make_scan(cabinet, robot, 0.01, rng, 1));
    auto pts = std::make_unique<ScanPoints>();
    auto lines = std::make_unique<Lines>();
    ScanInterpreter interp;
    interp.interpret(*scan, *pts);
    LineExtractor extractor;
    extractor.extract(*pts, *lines);
    return front_line_check(*lines, 0.5, 0.05, 0.15);
  };
  const FrontLine facing = check_from({0.0, 0.0, 0.0});
  REQUIRE(facing.found);
  CHECK(facing.distance == Approx(0.35).margin(0.01));
  CHECK(std::fabs(facing.angle_error) < 0.02);
  // Turned away by 0.2 rad: the front is no longer perpendicular to the x axis.
  CHECK_FALSE(check_from({0.0, 0.0, 0.2}).found);
  // Shifted 0.15 m sideways: the front no longer reaches 0.15 m beyond the axis on one side.
  CHECK_FALSE(check_from({0.0, 0.15, 0.0}).found);
}
