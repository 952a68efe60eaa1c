// Test-only mini world for the laser-only missions: wall segments, a ray-cast PICO laser (no
// return = 0, like the original simulator), perfect holonomic motion and footprint clearance.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "mission/twist.hpp"
#include "msgs/laser_scan.hpp"

namespace pp::mission::test {

using Walls = std::vector<Segment>;

// A thin-walled rectangular room [0, w] x [0, h] with an exit of `width` in one wall, starting
// `offset` from the wall's lower end (min x or min y), and a corridor of `length` open at its far end.
enum class Side { east, north, west, south };
struct Room {
  Walls walls;
  double w = 0.0, h = 0.0;
  Side side = Side::east;
  Vec2 entrance_mid;  // world frame
  Vec2 direction;     // into the corridor
  double width = 0.0;
  Segment finish;  // 3 m into the corridor
};
Room make_room(double w, double h, Side side, double offset, double width, double length = 4.0);
Walls closed_room(double w, double h);

// One PICO scan from `pose` (1000 beams, -2..2 rad); noise_m uniform in [-noise, noise].
msgs::LaserScan cast_scan(const Walls& walls, const Pose2& pose, double noise_m = 0.0, uint64_t seed = 1);

// Smallest distance between the robot's footprint rectangle at `pose` and any wall.
double clearance(const Walls& walls, const Pose2& pose);

// Exact motion under a constant robot-frame twist for dt.
Pose2 integrate(const Pose2& pose, const Twist& t, double dt);

// True when every footprint corner is on the far side of `line` from `inside`.
bool footprint_past(const Pose2& pose, const Segment& line, Vec2 inside);

}  // namespace pp::mission::test
