// Path checks and blocked-route replanning: a box or a person standing on the route blocks it, a
// replan goes around (or through the other door), a start next to a wall is not "blocked".
#include "planning/path_check.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "msgs/laser_scan.hpp"
#include "planning/global_planner.hpp"
#include "planning/route_block.hpp"

using namespace pp;
using namespace pp::planning;

namespace {

GridSpec grid(int rows, int cols) {
  GridSpec g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = 0.05;
  return g;
}

// Two corridors from left to right around a central block: y in [0.2, 1.2] and [2.2, 3.2].
Costmap two_corridors() {
  Costmap cm(grid(70, 130));
  cm.add_static_segment({{0.2, 0.2}, {6.2, 0.2}});
  cm.add_static_segment({{0.2, 3.2}, {6.2, 3.2}});
  cm.add_static_segment({{0.2, 0.2}, {0.2, 3.2}});
  cm.add_static_segment({{6.2, 0.2}, {6.2, 3.2}});
  for (double y = 1.2; y <= 2.2 + 1e-9; y += 0.05) cm.add_static_segment({{1.5, y}, {4.9, y}});
  cm.update(0.0);
  return cm;
}

// Two rooms side by side, x in [0.2, 3.0] and [3.0, 5.8], joined only by a door at x = 3.0,
// y in [0.75, 1.65]; `door` is its index.
Costmap two_rooms(int& door) {
  Costmap cm(grid(60, 120));
  cm.add_static_segment({{0.2, 0.2}, {5.8, 0.2}});
  cm.add_static_segment({{0.2, 2.2}, {5.8, 2.2}});
  cm.add_static_segment({{0.2, 0.2}, {0.2, 2.2}});
  cm.add_static_segment({{5.8, 0.2}, {5.8, 2.2}});
  cm.add_static_segment({{3.0, 0.2}, {3.0, 0.75}});
  cm.add_static_segment({{3.0, 1.65}, {3.0, 2.2}});
  door = cm.add_door(
      {{{2.9, 0.75}, {3.1, 0.75}}, {{3.1, 0.75}, {3.1, 1.65}}, {{3.1, 1.65}, {2.9, 1.65}}, {{2.9, 1.65}, {2.9, 0.75}}});
  cm.update(0.0);
  return cm;
}

double max_y(const msgs::Path& p, uint32_t from, uint32_t to) {
  double m = -1e9;
  for (uint32_t i = from; i < to && i < p.count; ++i) m = std::max(m, p.poses[i].y);
  return m;
}

}  // namespace

TEST_CASE("a clear path is not blocked, a box on it is, at the right segment", "[planning][replan]") {
  Costmap cm = two_corridors();
  GlobalPlanner planner(cm.spec());
  msgs::Path path;
  REQUIRE(planner.plan(cm, {0.6, 0.7, 0.0}, {5.8, 0.7, 0.0}, path).status == PlanStatus::ok);
  CHECK_FALSE(path_blocked(path, cm));
  CHECK(max_y(path, 0, path.count) < 1.2);  // the lower corridor
  cm.mark_disc({3.2, 0.7}, 0.15, 50.0);     // a box in the lower corridor
  cm.update(1.0);
  const PathCheck pc = check_path(path, cm);
  REQUIRE(pc.blocked);
  CHECK(pc.point.x == Approx(3.2).margin(0.4));
  CHECK(pc.door == -1);
  CHECK(position(path.poses[pc.segment]).x < pc.point.x + 0.11);
  // From a pose past the box, the rest of the path is clear.
  uint32_t past = 0;
  while (past < path.count && path.poses[past].x < 3.8) ++past;
  CHECK_FALSE(path_blocked(path, cm, past));
}

TEST_CASE("blocked-route replanning: the replan takes the other corridor", "[planning][replan]") {
  Costmap cm = two_corridors();
  GlobalPlanner planner(cm.spec());
  msgs::Path path;
  REQUIRE(planner.plan(cm, {0.6, 0.7, 0.0}, {5.8, 0.7, 0.0}, path).status == PlanStatus::ok);
  // A person stands still in the middle of the 1 m corridor: the corridor is closed for the robot
  // (0.4 m person + 2 x 0.15 lethal radius leaves less than the 0.3 m either side).
  cm.mark_disc({3.2, 0.7}, 0.25, 50.0);
  cm.update(1.0);
  REQUIRE(path_blocked(path, cm));
  const PlanResult r = planner.plan(cm, {0.6, 0.7, 0.0}, {5.8, 0.7, 0.0}, path);
  REQUIRE(r.status == PlanStatus::ok);
  CHECK_FALSE(path_blocked(path, cm));
  CHECK(max_y(path, 0, path.count) > 2.2);  // through the upper corridor
  // When the person has left (decayed), the short route is back.
  cm.update(60.0);
  REQUIRE(planner.plan(cm, {0.6, 0.7, 0.0}, {5.8, 0.7, 0.0}, path).status == PlanStatus::ok);
  CHECK(max_y(path, 0, path.count) < 1.2);
}

TEST_CASE("a path blocked by a closed door names the door", "[planning][replan]") {
  int door = -1;
  Costmap cm = two_rooms(door);
  GlobalPlanner planner(cm.spec());
  msgs::Path path;
  REQUIRE(planner.plan(cm, {1.0, 1.2, 0.0}, {5.0, 1.2, 0.0}, path).status == PlanStatus::ok);
  CHECK_FALSE(path_blocked(path, cm));
  cm.set_door_closed(door, true);
  cm.update(0.0);
  const PathCheck pc = check_path(path, cm);
  REQUIRE(pc.blocked);
  CHECK(pc.door == door);
  CHECK(planner.plan(cm, {1.0, 1.2, 0.0}, {5.0, 1.2, 0.0}, path).status == PlanStatus::no_route);
}

TEST_CASE("a path starting next to a wall is not blocked by the robot's own position", "[planning][replan]") {
  Costmap cm(grid(60, 60));
  cm.add_static_segment({{0.2, 0.2}, {0.2, 2.8}});
  cm.update(0.0);
  GlobalPlanner planner(cm.spec());
  msgs::Path path;
  REQUIRE(planner.plan(cm, {0.3, 1.5, 0.0}, {2.5, 1.5, 0.0}, path).status == PlanStatus::ok);
  CHECK_FALSE(path_blocked(path, cm));
  // But an obstacle further along is seen.
  cm.mark_disc({1.5, 1.5}, 0.1, 10.0);
  cm.update(0.0);
  CHECK(path_blocked(path, cm));
}

TEST_CASE("blocking a route: a door near the point is closed, elsewhere a keep-out disc that expires",
          "[planning][replan]") {
  Costmap cm(grid(60, 120));
  const int door = cm.add_door(
      {{{2.9, 0.75}, {3.1, 0.75}}, {{3.1, 0.75}, {3.1, 1.65}}, {{3.1, 1.65}, {2.9, 1.65}}, {{2.9, 1.65}, {2.9, 0.75}}});
  cm.update(0.0);
  CHECK(block_route_at(cm, {2.6, 1.2}, 0.0) == door);
  CHECK(cm.door_closed(door));
  RouteBlockConfig cfg;
  cfg.keepout_s = 10.0;
  CHECK(block_route_at(cm, {5.0, 1.2}, 0.0, cfg) == -1);
  cm.update(9.9);
  CHECK(cm.cost_at({5.0, 1.2}) == kOccupied);
  CHECK(cm.cost_at({5.25, 1.2}) == kOccupied);
  CHECK(cm.cost_at({5.4, 1.2}) != kOccupied);
  cm.update(10.1);
  CHECK(cm.cost_at({5.0, 1.2}) == kFree);
}

// Issue 13's crowded hallway (hospital_crowd seed 8, order 3 0 1 5 4 2 6): the laser took a person
// in the only doorway to cabinet 4 for a closed door, and from the hallway beside it no beam passed
// the doorway to open it again; with no route the robot stood there waiting for one (400 s, struck
// 20 times, never done). With no route at all the closed doors are reopened, and the laser closes
// again whatever really is closed when the robot looks.
TEST_CASE("no route with the doors closed: they are reopened, and the laser closes a real one again",
          "[planning][replan]") {
  int door = -1;
  Costmap cm = two_rooms(door);
  GlobalPlanner planner(cm.spec());
  msgs::Path path;
  // Closed by the laser: the returns of a wall across the doorway, at x = 2.95.
  msgs::LaserScan scan{};
  scan.count = 101;
  scan.angle_min = -0.5f;
  scan.angle_increment = 0.01f;
  scan.range_min = 0.01f;
  scan.range_max = 10.0f;
  for (uint32_t i = 0; i < scan.count; ++i) {
    const double a = scan.angle_min + i * scan.angle_increment;
    scan.ranges[i] = static_cast<float>(1.05 / std::cos(a));
  }
  cm.mark_scan({1.9, 1.2, 0.0}, scan, 0.0, nullptr);
  cm.update(100.0);  // the returns themselves have decayed from the obstacle layer: the door stays
  REQUIRE(cm.door_closed(door));
  CHECK(planner.plan(cm, {1.0, 1.2, 0.0}, {5.0, 1.2, 0.0}, path).status == PlanStatus::no_route);
  CHECK(cm.reopen_doors() == 1);
  cm.update(100.0);
  CHECK_FALSE(cm.door_closed(door));
  CHECK(planner.plan(cm, {1.0, 1.2, 0.0}, {5.0, 1.2, 0.0}, path).status == PlanStatus::ok);
  CHECK(cm.reopen_doors() == 0);
  // Looking again at a door that is closed closes it again.
  cm.mark_scan({1.9, 1.2, 0.0}, scan, 100.0, nullptr);
  cm.update(100.0);
  CHECK(cm.door_closed(door));
  // Closed on a blocked route's guess: reopened the same way.
  cm.reopen_doors();
  REQUIRE(block_route_at(cm, {2.6, 1.2}, 200.0) == door);
  cm.update(200.0);
  CHECK(planner.plan(cm, {1.0, 1.2, 0.0}, {5.0, 1.2, 0.0}, path).status == PlanStatus::no_route);
  CHECK(cm.reopen_doors() == 1);
  cm.update(200.0);
  CHECK(planner.plan(cm, {1.0, 1.2, 0.0}, {5.0, 1.2, 0.0}, path).status == PlanStatus::ok);
}
