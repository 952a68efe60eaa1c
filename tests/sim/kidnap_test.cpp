// The kidnap fault: the robot is carried away to a free pose, and its odometry does not notice.
#include <catch2/catch.hpp>

#include "sim/map_builder.hpp"
#include "support.hpp"

using namespace pp;
using namespace pp::sim;
using namespace pp::sim::test;

TEST_CASE("kidnap: the robot is carried 2 m to a free pose, odometry unchanged", "[sim][faults]") {
  const map::Map m = MapBuilder().room(-5, -5, 5, 5).build();
  scenario::Scenario sc = drive_scenario();
  scenario::Fault f;
  f.kind = scenario::FaultKind::kidnap;
  f.from_s = 1.0;
  f.to_s = 1.0;
  f.magnitude = 2.0;
  sc.faults = {f};
  World w = make_world(m, sc);
  const Pose2 before = w.pose();
  msgs::Odometry odom_before{}, odom_after{};
  w.odometry(900'000'000, odom_before);
  w.advance_to(1'100'000'000);
  w.odometry(1'100'000'000, odom_after);
  const Pose2 after = w.pose();
  CHECK(norm(position(after) - position(before)) == Approx(2.0).margin(1e-9));
  CHECK(after.theta == Approx(before.theta));
  CHECK(w.clearance() >= 0.2);
  CHECK(odom_after.x == Approx(odom_before.x));
  CHECK(odom_after.y == Approx(odom_before.y));
  w.advance_to(3'000'000'000);  // once only
  CHECK(norm(position(w.pose()) - position(after)) < 1e-9);
}
