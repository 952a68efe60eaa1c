// Pure geometry of the 5 cm stop: the rectangular footprint against laser points, swept along a
// constant twist, and the largest fraction of a command that keeps it clear. No state, no allocation:
// callers pass the point arrays and the scratch space.
#pragma once

#include <cstddef>

#include "core/geometry.hpp"

namespace pp::safety {

// Axis-aligned rectangle in the robot frame (x forward, y left), around the base centre.
struct Footprint {
  double x_min = -0.10;
  double x_max = 0.10;
  double y_min = -0.20;
  double y_max = 0.20;
};

// A velocity in the robot frame: m/s and rad/s (counter-clockwise).
struct Twist {
  double vx = 0.0;
  double vy = 0.0;
  double w = 0.0;
};

// Distance from the footprint boundary to p (robot frame): positive outside (Euclidean distance,
// so exact near the corners), 0 on the boundary, negative inside (minus the distance to the nearest edge).
double signed_distance(const Footprint& footprint, Vec2 p) noexcept;

// Distance from the farthest footprint point to the base centre.
double circumradius(const Footprint& footprint) noexcept;

// The pose reached from the origin after following `twist` for time t (exact arc, not Euler).
Pose2 pose_after(const Twist& twist, double t) noexcept;

// The smallest signed distance between the footprint placed at `pose` and any of the points
// (points and pose in the same frame). +infinity when n == 0.
double footprint_clearance(const Footprint& footprint, const Pose2& pose, const Vec2* points, std::size_t n) noexcept;

// How far along a sweep the footprint stays clear. The footprint starts at `start` and follows
// start ⊕ pose_after(twist, u) for u in [0, u_max]. Point i must keep a signed distance of at least
// thresholds[i]. Returns the largest u in [0, u_max] up to which every sample was clear (u_max when the
// whole sweep is clear), refined by bisection between the last clear and the first violating sample.
// `resolution` (m) bounds how far any footprint point near the points moves between two samples; the
// minimum between two samples can be missed by at most about half of it.
double safe_travel(const Footprint& footprint, const Pose2& start, const Twist& twist, double u_max, const Vec2* points,
                   const double* thresholds, std::size_t n, double resolution) noexcept;

// Per-point thresholds for the "never trap the robot" rule, written to thresholds[0..n).
// T = clamp(min(min_clearance, current clearance), 0, min_clearance); point i gets min(d_i, T), where d_i
// is its distance to the footprint at `start`. So while the robot is clear, every point must stay
// min_clearance away; once something is inside the margin, no point may come closer than the nearest one
// already is (motion away or along stays allowed, motion toward is not); a point already touching or
// inside may not go deeper. Returns the current clearance (min d_i, +infinity when n == 0).
double escape_thresholds(const Footprint& footprint, const Pose2& start, double min_clearance, const Vec2* points,
                         std::size_t n, double* thresholds) noexcept;

// How the base comes to a stop after a command: it keeps the command for reaction_time, then brakes
// along the same path (the whole twist scaled down uniformly) within both decelerations.
struct StopModel {
  double reaction_time = 0.0;        // s
  double brake_decel = 1.0;          // m/s^2
  double angular_brake_decel = 3.0;  // rad/s^2
};

// Path parameter (time at the full twist) covered until stopped when the twist is scaled by s:
// U(s) = s * reaction_time + s^2 * B / 2 with B = max(|v| / brake_decel, |w| / angular_brake_decel).
double stop_travel(const Twist& twist, double s, const StopModel& stop) noexcept;

// The inverse of stop_travel in s (clamped to [0, 1]): the largest scale whose stop fits in travel u.
double scale_for_travel(const Twist& twist, double u, const StopModel& stop) noexcept;

struct SafeScale {
  double scale = 1.0;      // largest s in [0, 1] such that s * twist stops clear
  double clearance = 0.0;  // clearance of the footprint at the start pose
};

// Scratch space for largest_safe_scale, owned by the caller (preallocated, capacity >= n).
struct SweepScratch {
  Vec2* points = nullptr;
  double* thresholds = nullptr;
  std::size_t capacity = 0;
};

// The largest scale s in [0, 1] such that the footprint, swept from `start` along s * twist until it has
// stopped (stop_travel), keeps the escape thresholds (see escape_thresholds). Points beyond the reach of
// the sweep are skipped. Fails safe: scale 0 when scratch.capacity < n.
SafeScale largest_safe_scale(const Footprint& footprint, const Pose2& start, const Twist& twist, const StopModel& stop,
                             double min_clearance, const Vec2* points, std::size_t n, double resolution,
                             const SweepScratch& scratch) noexcept;

}  // namespace pp::safety
