// Costmap: inflation values, doors, laser marking with ray-trace clearing, decay, door inference.
#include "planning/costmap.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace pp;
using namespace pp::planning;

namespace {

GridSpec grid(int rows, int cols, double res = 0.05) {
  GridSpec g;
  g.rows = rows;
  g.cols = cols;
  g.resolution = res;
  return g;
}

// A scan from pose whose every beam returns `range` (or no return when range <= 0).
msgs::LaserScan uniform_scan(float range, uint32_t beams = 1000) {
  msgs::LaserScan s;
  s.angle_min = -2.0;
  s.angle_increment = 4.0 / 999.0;
  s.range_min = 0.01f;
  s.range_max = 10.0f;
  s.count = beams;
  for (uint32_t i = 0; i < beams; ++i) s.ranges[i] = range;
  return s;
}

// A one-beam scan straight ahead of the laser.
msgs::LaserScan single_beam(float range) {
  msgs::LaserScan s;
  s.angle_min = 0.0;
  s.angle_increment = 0.0;
  s.range_min = 0.01f;
  s.range_max = 10.0f;
  s.count = 1;
  s.ranges[0] = range;
  return s;
}

// A door across a corridor at x in [2.02, 2.22], y in [0.5, 1.4] (off the cell boundaries), looked
// at from kDoorLaser by a 30-beam fan.
int add_corridor_door(Costmap& cm) {
  const std::vector<Segment> outline{
      {{2.02, 0.5}, {2.22, 0.5}}, {{2.22, 0.5}, {2.22, 1.4}}, {{2.22, 1.4}, {2.02, 1.4}}, {{2.02, 1.4}, {2.02, 0.5}}};
  const int d = cm.add_door(outline);
  cm.update(0.0);
  return d;
}

const Pose2 kDoorLaser{1.0, 0.95, 0.0};

// The fan from kDoorLaser with every beam ending at x.
msgs::LaserScan fan_to(double x) {
  msgs::LaserScan s = uniform_scan(0.0f, 0);
  s.angle_min = -0.3;
  s.angle_increment = 0.6 / 29.0;
  s.count = 30;
  for (uint32_t i = 0; i < s.count; ++i)
    s.ranges[i] = static_cast<float>((x - kDoorLaser.x) / std::cos(s.angle_min + i * s.angle_increment));
  return s;
}

}  // namespace

TEST_CASE("inflation: lethal inside the lethal radius, quadratic falloff to the preferred radius",
          "[planning][costmap]") {
  Costmap cm(grid(41, 41));
  cm.set_static(20, 20, true);
  cm.update(0.0);
  CHECK(cm.cost(20, 20) == kOccupied);
  // Clearance of a cell k cells away along a row: k*0.05 - 0.025 (to the occupied cell's edge).
  CHECK(cm.clearance(20, 23) == Approx(0.125).margin(1e-6));
  CHECK(cm.cost(20, 23) == kLethal);  // 0.125 < 0.15
  // k = 4: clearance 0.175, cost = 252 * ((0.45 - 0.175) / 0.30)^2 = 211.75 -> 212
  CHECK(cm.clearance(20, 24) == Approx(0.175).margin(1e-6));
  CHECK(cm.cost(20, 24) == 212);
  // k = 7: 0.325 -> 252 * (0.125/0.3)^2 = 43.75 -> 44
  CHECK(cm.cost(20, 27) == 44);
  // k = 9: 0.425 -> 252 * (0.025/0.3)^2 = 1.75 -> 2 ; k = 10: 0.475 -> 0
  CHECK(cm.cost(20, 29) == 2);
  CHECK(cm.cost(20, 30) == kFree);
  // Diagonal (3, 4): distance 5 cells -> 0.225 clearance -> 252 * (0.225/0.3)^2 = 141.75 -> 142
  CHECK(cm.cost(23, 24) == 142);
  // Outside the grid counts as occupied.
  CHECK(cm.cost(-1, 0) == kOccupied);
  CHECK(cm.cost(0, 41) == kOccupied);
}

TEST_CASE("doors: a closed door is occupied, an open one is not", "[planning][costmap]") {
  Costmap cm(grid(40, 40));
  // A door polygon 0.2 x 0.9 m at x in [0.9, 1.1], y in [0.5, 1.4].
  const std::vector<Segment> outline{
      {{0.9, 0.5}, {1.1, 0.5}}, {{1.1, 0.5}, {1.1, 1.4}}, {{1.1, 1.4}, {0.9, 1.4}}, {{0.9, 1.4}, {0.9, 0.5}}};
  const int d = cm.add_door(outline);
  CHECK(d == 0);
  CHECK(cm.door_count() == 1);
  cm.update(0.0);
  const Cell mid = world_to_cell(cm.spec(), {1.0, 1.0});
  CHECK(cm.door_at(mid.row, mid.col) == 0);
  CHECK(cm.cost(mid.row, mid.col) == kFree);
  cm.set_door_closed(d, true);
  cm.update(0.0);
  CHECK(cm.door_closed(d));
  CHECK(cm.cost(mid.row, mid.col) == kOccupied);
  CHECK(cm.static_occupied(mid.row, mid.col));
  CHECK(cm.door_near({1.5, 1.0}, 0.5) == 0);
  CHECK(cm.door_near({2.0, 1.0}, 0.5) == -1);
  cm.set_door_closed(d, false);
  cm.update(0.0);
  CHECK(cm.cost(mid.row, mid.col) == kFree);
}

TEST_CASE("laser marking: endpoint marked, cells before it cleared (ray tracing)", "[planning][costmap]") {
  Costmap cm(grid(40, 80));
  const Pose2 laser{0.5, 1.0, 0.0};
  // A person stands 1.0 m ahead: the beam ends there.
  cm.mark_scan(laser, single_beam(1.0f), 0.0);
  cm.update(0.0);
  const Cell person = world_to_cell(cm.spec(), {1.5, 1.0});
  CHECK(cm.obstacle_marked(person.row, person.col, 0.0));
  CHECK(cm.cost(person.row, person.col) == kOccupied);
  const Cell before = world_to_cell(cm.spec(), {1.2, 1.0});
  CHECK_FALSE(cm.obstacle_marked(before.row, before.col, 0.0));
  // The person walked away: the same beam now reaches 2.5 m and clears the old cell.
  cm.mark_scan(laser, single_beam(2.5f), 0.5);
  cm.update(0.5);
  CHECK_FALSE(cm.obstacle_marked(person.row, person.col, 0.5));
  CHECK(cm.cost(person.row, person.col) != kOccupied);
  const Cell wall = world_to_cell(cm.spec(), {3.0, 1.0});
  CHECK(cm.obstacle_marked(wall.row, wall.col, 0.5));
}

TEST_CASE("laser marking: a beam with no return clears up to clear_range", "[planning][costmap]") {
  Costmap cm(grid(40, 80));
  const Pose2 laser{0.5, 1.0, 0.0};
  cm.mark_scan(laser, single_beam(1.0f), 0.0);
  const Cell person = world_to_cell(cm.spec(), {1.5, 1.0});
  REQUIRE(cm.obstacle_marked(person.row, person.col, 0.0));
  cm.mark_scan(laser, single_beam(0.0f), 0.1);  // below range_min: no return, not "obstacle at 0"
  CHECK_FALSE(cm.obstacle_marked(person.row, person.col, 0.1));
  const Cell at_robot = world_to_cell(cm.spec(), {0.5, 1.0});
  CHECK_FALSE(cm.obstacle_marked(at_robot.row, at_robot.col, 0.1));
}

TEST_CASE("decay: an obstacle not re-observed fades after obstacle_decay_s", "[planning][costmap]") {
  CostmapConfig cfg;
  cfg.obstacle_decay_s = 8.0;
  Costmap cm(grid(40, 80), cfg);
  // Seen from behind a corner so no later beam passes through it.
  cm.mark_scan({0.5, 1.0, 0.0}, single_beam(1.0f), 10.0);
  const Cell c = world_to_cell(cm.spec(), {1.5, 1.0});
  cm.update(17.9);
  CHECK(cm.cost(c.row, c.col) == kOccupied);
  cm.update(18.1);
  CHECK(cm.cost(c.row, c.col) == kFree);
  // Re-observing extends it.
  cm.mark_scan({0.5, 1.0, 0.0}, single_beam(1.0f), 20.0);
  cm.update(27.0);
  CHECK(cm.cost(c.row, c.col) == kOccupied);
  cm.clear_obstacles();
  cm.update(27.0);
  CHECK(cm.cost(c.row, c.col) == kFree);
}

TEST_CASE("laser endpoints on the known map are not marked as obstacles", "[planning][costmap]") {
  Costmap cm(grid(40, 80));
  cm.add_static_segment({{2.0, 0.0}, {2.0, 2.0}});
  cm.update(0.0);
  cm.mark_scan({0.5, 1.0, 0.0}, single_beam(1.52f), 0.0);  // hits the wall, 2 cm noise
  const Cell hit = world_to_cell(cm.spec(), {2.02, 1.0});
  CHECK_FALSE(cm.obstacle_marked(hit.row, hit.col, 0.0));
  cm.mark_scan({0.5, 1.0, 0.0}, single_beam(1.2f), 0.0);  // 0.3 m before the wall: a real obstacle
  const Cell box = world_to_cell(cm.spec(), {1.7, 1.0});
  CHECK(cm.obstacle_marked(box.row, box.col, 0.0));
}

TEST_CASE("tracked obstacles: static ones marked as boxes, dynamic ones left to the controller",
          "[planning][costmap]") {
  Costmap cm(grid(40, 80));
  msgs::Obstacles obs;
  obs.count = 2;
  obs.items[0].x = 1.0;
  obs.items[0].y = 1.0;
  obs.items[0].length = 0.3;
  obs.items[0].width = 0.3;
  obs.items[1] = obs.items[0];
  obs.items[1].x = 3.0;
  obs.items[1].dynamic = true;
  cm.mark_obstacles(obs, 0.0);
  cm.update(0.0);
  CHECK(cm.cost_at({1.0, 1.0}) == kOccupied);
  CHECK(cm.cost_at({1.14, 1.14}) == kOccupied);
  CHECK(cm.cost_at({1.2, 1.0}) != kOccupied);
  CHECK(cm.cost_at({3.0, 1.0}) == kFree);
  cm.update(2.1);  // tracked_decay_s = 2
  CHECK(cm.cost_at({1.0, 1.0}) == kFree);
}

TEST_CASE("door state inferred from the laser: beams ending in it close it, beams through open it",
          "[planning][costmap]") {
  Costmap cm(grid(60, 80));
  const int d = add_corridor_door(cm);
  // Closed: every beam ends just behind the door's near face (x = 2.03).
  cm.mark_scan(kDoorLaser, fan_to(2.03), 0.0);
  CHECK(cm.door_closed(d));
  // Open again: beams pass through to a wall at x = 4.
  cm.mark_scan(kDoorLaser, fan_to(4.0), 1.0);
  CHECK_FALSE(cm.door_closed(d));
}

TEST_CASE("collect_occupied returns occupied cell centres near a point", "[planning][costmap]") {
  Costmap cm(grid(40, 40));
  cm.set_static(10, 10, true);
  cm.set_static(10, 30, true);
  cm.update(0.0);
  Vec2 pts[8];
  const uint32_t n = cm.collect_occupied({0.5, 0.5}, 0.3, pts, 8);
  REQUIRE(n == 1);
  CHECK(pts[0].x == Approx(0.525));
  CHECK(pts[0].y == Approx(0.525));
}

TEST_CASE("door inference: beams grazing along a closed door's face do not open it", "[planning][costmap]") {
  // A wall along y = 1.02 with a doorway x in [2.0, 2.9] holding a door polygon y in [1.02, 1.22];
  // an end wall at x = 5.
  Costmap cm(grid(60, 120));
  cm.add_static_segment({{0.0, 1.02}, {2.0, 1.02}});
  cm.add_static_segment({{2.9, 1.02}, {5.5, 1.02}});
  cm.add_static_segment({{0.0, 1.22}, {2.0, 1.22}});
  cm.add_static_segment({{2.9, 1.22}, {5.5, 1.22}});
  cm.add_static_segment({{5.0, 0.0}, {5.0, 1.02}});
  const int d = cm.add_door(
      {{{2.0, 1.02}, {2.9, 1.02}}, {{2.9, 1.02}, {2.9, 1.22}}, {{2.9, 1.22}, {2.0, 1.22}}, {{2.0, 1.22}, {2.0, 1.02}}});
  cm.set_door_closed(d, true);
  cm.update(0.0);
  // The laser is 2 cm below the wall line: beams at tiny angles run through the door's face cells
  // (same cell row as the face) to the end wall without touching the door. They do not pass through
  // the doorway, so the door stays closed.
  msgs::LaserScan s;
  s.angle_min = 0.0;
  s.angle_increment = 0.0004;
  s.range_min = 0.01f;
  s.range_max = 10.0f;
  s.count = 10;
  const Pose2 laser{0.5, 1.0, 0.0};
  for (uint32_t i = 0; i < s.count; ++i) s.ranges[i] = static_cast<float>(4.5 / std::cos(i * s.angle_increment));
  const Cell face = world_to_cell(cm.spec(), {2.5, 1.02});
  REQUIRE(cm.door_at(face.row, face.col) == d);
  REQUIRE(world_to_cell(cm.spec(), {2.5, 1.0 + 2.5 * 0.0036}).row == face.row);
  cm.mark_scan(laser, s, 0.0);
  CHECK(cm.door_closed(d));
  // Beams through the doorway (from below, crossing it) do open it.
  const Pose2 below{2.45, 0.5, kPi / 2};
  s.angle_min = -0.2;
  s.angle_increment = 0.04;
  for (uint32_t i = 0; i < s.count; ++i) s.ranges[i] = 2.0f;
  cm.mark_scan(below, s, 1.0);
  CHECK_FALSE(cm.door_closed(d));
}

TEST_CASE("laser endpoints on a person (a dynamic track) are neither marked nor close a door", "[planning][costmap]") {
  Costmap cm(grid(60, 80));
  const int d = add_corridor_door(cm);
  // A person standing in the doorway: the beams end on its near side, as on a closed door's face.
  const msgs::LaserScan s = fan_to(2.03);
  msgs::Obstacles people;
  people.count = 1;
  people.items[0].x = 2.2;
  people.items[0].y = 0.95;
  people.items[0].length = people.items[0].width = 0.4;
  people.items[0].vy = 0.5;
  people.items[0].dynamic = true;
  cm.mark_scan(kDoorLaser, s, 0.0, &people);
  cm.update(0.0);
  CHECK_FALSE(cm.door_closed(d));
  CHECK(cm.cost_at({2.03, 0.95}) != kOccupied);
  // The same returns without the track (or from a static one): a closed door, and marked.
  people.items[0].dynamic = false;
  cm.mark_scan(kDoorLaser, s, 0.1, &people);
  cm.update(0.1);
  CHECK(cm.door_closed(d));
}
