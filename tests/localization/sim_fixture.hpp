// Test-only synthetic world for the localization tests: an asymmetric L-shaped room with two
// cabinets, a closet behind a door and a start area, a ray caster producing 1000-beam scans with
// 1 cm noise, and a drive loop with drifting odometry. Independent of modules/sim on purpose.
#pragma once

#include <functional>
#include <vector>

#include "core/geometry.hpp"
#include "localization/localizer.hpp"
#include "localization/rng.hpp"
#include "map/map.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/odometry.hpp"

namespace pp::loctest {

// The test map. The door (closet entrance at x = 6, y in [1.0, 1.8]) is part of the map's doors.
map::Map make_test_map();

// Everything the laser can hit.
struct World {
  std::vector<Segment> solid;
};
// The map's walls and cabinets, plus its door when closed.
World world_from_map(const map::Map& map, bool door_closed);
// The map's walls and cabinets, plus door i when door_closed[i].
World world_from_map(const map::Map& map, const std::vector<bool>& door_closed);
// Adds an axis-aligned box (an unknown obstacle).
void add_box(World& world, double x0, double y0, double x1, double y1);

// A 1000-beam PICO scan from pose, with N(0, noise) range noise; no return -> 0.
void cast_scan(const World& world, const Pose2& pose, double noise, localization::Rng& rng, msgs::LaserScan& scan);

struct Twist {
  double vx = 0.0, vy = 0.0, w = 0.0;
};

// Per-sample record of a run.
struct Sample {
  int step = 0;
  Pose2 truth;
  localization::Estimate estimate;
  double error_xy = 0.0;
  double error_theta = 0.0;  // absolute, rad
  double clearance = 0.0;    // m from the true pose to the nearest solid segment (scenario sanity)
};

// Robot + odometry simulation at 30 Hz. Odometry integrates the commanded twist scaled by
// (1 + drift) per component, so it drifts away from the truth.
class Drive {
 public:
  Drive(const World& world, Pose2 start, double drift_x, double drift_y, double drift_w, uint64_t seed);
  // Advances one period with twist, feeds odometry and scan to the localizer, records a sample.
  Sample step(localization::Localizer& loc, const Twist& twist);
  // Teleports the truth (a kidnapping); odometry does not notice.
  void teleport(const Pose2& pose) { truth_ = pose; }
  const Pose2& truth() const { return truth_; }
  World& world() { return world_; }
  int steps() const { return steps_; }

 private:
  World world_;
  Pose2 truth_;
  Pose2 odom_{};
  double drift_x_, drift_y_, drift_w_;
  localization::Rng rng_;
  msgs::LaserScan scan_{};
  int steps_ = 0;
};

// Holonomic go-to on the truth (the test's perfect driver): translational speed up to vmax
// toward the waypoint, turning toward the direction of travel.
Twist go_to(const Pose2& truth, Vec2 target, double vmax);

// Position and heading RMSE and the max position error over samples [from, end).
struct Errors {
  double rmse_xy = 0.0, rmse_theta = 0.0, max_xy = 0.0;
  int count = 0;
};
Errors errors(const std::vector<Sample>& samples, size_t from);

}  // namespace pp::loctest
