// Corridor centre-line following and the stop rule, closed loop in a straight corridor along +x
// whose entrance is the gap in a room wall at x = 0.
#include "mission/corridor_driver.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "mini_world.hpp"
#include "sensing/scan_interpreter.hpp"

using namespace pp;
using namespace pp::mission;
using namespace pp::mission::test;

namespace {

Walls corridor(double width, double length) {
  const double hw = 0.5 * width;
  return {{{0, -3}, {0, -hw}}, {{0, hw}, {0, 3}}, {{0, -hw}, {length, -hw}}, {{0, hw}, {length, hw}}};
}

struct Run {
  Pose2 end;
  double min_clearance = 1e9;
  double max_offset_after_1m5 = 0.0;  // true |y| once 1.5 m in
  double max_heading_error_after_1m5 = 0.0;
  bool finished = false;
  double progress = 0.0;
};

Run drive(double width, double length, Pose2 start, Vec2 believed_mid, double believed_angle, double heading_offset,
          double noise = 0.0) {
  const Walls walls = corridor(width, length);
  CorridorDriver driver;
  driver.start(believed_mid, Vec2{std::cos(believed_angle), std::sin(believed_angle)}, width, heading_offset);
  sensing::ScanInterpreter interpreter;
  sensing::ScanPoints points;
  Run run;
  Pose2 pose = start;
  const double dt = 0.05;
  for (int k = 0; k < 1000 && !driver.finished(); ++k) {
    msgs::LaserScan scan = cast_scan(walls, pose, noise, k + 1);
    scan.header.stamp_ns = (k + 1) * 50'000'000LL;
    interpreter.interpret(scan, points);
    const Twist t = clip(driver.step(points, pose), 0.5, 1.2);
    pose = integrate(pose, t, dt);
    run.min_clearance = std::min(run.min_clearance, clearance(walls, pose));
    if (pose.x > 1.5) {
      run.max_offset_after_1m5 = std::max(run.max_offset_after_1m5, std::fabs(pose.y));
      run.max_heading_error_after_1m5 =
          std::max(run.max_heading_error_after_1m5, std::fabs(wrap_angle(pose.theta - heading_offset)));
    }
  }
  run.end = pose;
  run.finished = driver.finished();
  run.progress = driver.progress();
  return run;
}

}  // namespace

TEST_CASE("corridor: a wrong believed centre line is corrected from the side walls") {
  // Start 8 cm off the line, believed line 5 cm off and 0.03 rad askew.
  const Run run = drive(1.0, 4.0, Pose2{-0.3, 0.08, 0.0}, Vec2{0.0, 0.05}, 0.03, 0.0, 0.01);
  REQUIRE(run.finished);
  CHECK(run.max_offset_after_1m5 < 0.02);
  CHECK(run.max_heading_error_after_1m5 < 0.03);
  CHECK(run.min_clearance > 0.2);
}

TEST_CASE("corridor: stops 3.5 m in (or where the walls end), whole robot past 3 m and still between the walls") {
  for (double length : {3.6, 4.0, 12.0}) {
    const Run run = drive(1.0, length, Pose2{-0.3, 0.0, 0.0}, Vec2{0.0, 0.0}, 0.0, 0.0);
    REQUIRE(run.finished);
    CHECK(run.end.x - 0.10 > 3.3);
    // 3.5 m in, or sooner with the footprint's front at the walls' end.
    CHECK(run.end.x >= std::min(3.5, length - 0.10 - 0.07));
    CHECK(run.end.x + 0.10 <= length);
    CHECK(run.end.x < 3.55);
  }
}

TEST_CASE("corridor: a 90-degree bend is followed at the same heading, to where the walls end") {
  // 0.8 m wide, 2 m out along +x to the bend's middle, then 3 m along +y (left) or -y (right), open.
  for (double side : {1.0, -1.0}) {
    const double hw = 0.4, bx = 2.0, end = 3.0;
    const Walls walls = {{{0, -3}, {0, -hw}},
                         {{0, hw}, {0, 3}},
                         {{0, -side * hw}, {bx + hw, -side * hw}},  // the outer side, on to the far wall
                         {{bx + hw, -side * hw}, {bx + hw, side * end}},
                         {{0, side * hw}, {bx - hw, side * hw}},  // the inner side, round the corner
                         {{bx - hw, side * hw}, {bx - hw, side * end}}};
    CorridorDriver driver;
    driver.start({0.0, 0.0}, {1.0, 0.0}, 2.0 * hw, 0.0);
    sensing::ScanInterpreter interpreter;
    sensing::ScanPoints points;
    Pose2 pose{-0.3, 0.0, 0.0};
    double min_clearance = 1e9;
    for (int k = 0; k < 1000 && !driver.finished(); ++k) {
      msgs::LaserScan scan = cast_scan(walls, pose, 0.005, k + 1);
      scan.header.stamp_ns = (k + 1) * 50'000'000LL;
      interpreter.interpret(scan, points);
      pose = integrate(pose, clip(driver.step(points, pose), 0.5, 1.2), 0.05);
      min_clearance = std::min(min_clearance, clearance(walls, pose));
    }
    INFO("bend to the " << (side > 0 ? "left" : "right"));
    REQUIRE(driver.finished());
    CHECK(driver.bends() == 1);
    CHECK(driver.sideways());  // head-on, now sideways: the same heading
    CHECK(std::fabs(pose.theta) < 0.05);
    CHECK(std::fabs(pose.x - bx) < 0.05);       // on the second leg's centre line
    CHECK(side * pose.y + 0.20 <= end);         // still between the walls
    CHECK(side * pose.y + 0.20 >= end - 0.10);  // the front at their end
    CHECK(min_clearance > 0.15);
  }
}

TEST_CASE("corridor: a 0.5 m corridor is passed sideways with 10 cm to spare") {
  CorridorDriver d;
  CHECK(d.heading_offset_for(0.5, 0.0, 0.2) == Approx(kPi / 2));
  CHECK(d.heading_offset_for(0.5, 0.0, -0.2) == Approx(-kPi / 2));
  CHECK(d.heading_offset_for(1.0, 0.0, 2.0) == 0.0);
  for (double side : {kPi / 2, -kPi / 2}) {
    const Run run = drive(0.5, 4.0, Pose2{-0.4, 0.03, side}, Vec2{0.0, 0.02}, 0.0, side, 0.01);
    REQUIRE(run.finished);
    CHECK(run.min_clearance > 0.10);
    CHECK(run.max_offset_after_1m5 < 0.02);
    CHECK(run.end.x - 0.20 > 3.0);  // sideways the footprint reaches 0.2 m behind the centre
  }
}
