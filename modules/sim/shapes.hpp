// Solid shapes of the simulated world and the exact distance / overlap tests between the robot's
// rectangular footprint and them. "Touching" (distance 0) counts as overlapping.
#pragma once

#include <array>

#include "core/geometry.hpp"
#include "core/robot.hpp"

namespace pp::sim {

// An axis-aligned box in some local frame (for the footprint: the robot frame).
struct LocalBox {
  double min_x = 0.0, max_x = 0.0, min_y = 0.0, max_y = 0.0;
};

constexpr LocalBox kFootprint{robot::kFootprintXMin, robot::kFootprintXMax, robot::kFootprintYMin,
                              robot::kFootprintYMax};

// A solid rectangle centred on pose, `length` along the pose's x axis and `width` along its y.
struct Rect {
  Pose2 pose;
  double length = 0.4;
  double width = 0.4;
};

// A solid disc (a person).
struct Disc {
  Vec2 centre;
  double radius = 0.2;
};

// A box placed at a pose with its rotation computed once, for many tests against one pose.
struct PlacedBox {
  PlacedBox(const Pose2& pose, const LocalBox& box) noexcept;
  Vec2 to_local(Vec2 p) const noexcept {
    const double dx = p.x - pose.x, dy = p.y - pose.y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  Pose2 pose;
  LocalBox box;
  double c = 1.0, s = 0.0;
};

// Corners of `box` placed at `pose`, counter-clockwise from (min_x, min_y).
std::array<Vec2, 4> corners(const Pose2& pose, const LocalBox& box) noexcept;
std::array<Vec2, 4> corners(const Rect& rect) noexcept;
// The rectangle's four sides (closed, counter-clockwise).
std::array<Segment, 4> sides(const Rect& rect) noexcept;
// Radius of the smallest circle around pose's origin that contains the box.
double bounding_radius(const LocalBox& box) noexcept;

// Distance between the box at pose and a point / segment / rectangle / disc (all in the map
// frame); 0 when they touch or overlap.
double box_point_distance(const Pose2& pose, const LocalBox& box, Vec2 p) noexcept;
double box_segment_distance(const Pose2& pose, const LocalBox& box, const Segment& s) noexcept;
double box_rect_distance(const Pose2& pose, const LocalBox& box, const Rect& r) noexcept;
double box_disc_distance(const Pose2& pose, const LocalBox& box, const Disc& d) noexcept;

bool box_overlaps_segment(const Pose2& pose, const LocalBox& box, const Segment& s) noexcept;
// The same with the rotation precomputed.
double box_segment_distance(const PlacedBox& box, const Segment& s) noexcept;
bool box_overlaps_segment(const PlacedBox& box, const Segment& s) noexcept;
bool box_overlaps_disc(const PlacedBox& box, const Disc& d) noexcept;
bool box_overlaps_rect(const Pose2& pose, const LocalBox& box, const Rect& r) noexcept;
bool box_overlaps_disc(const Pose2& pose, const LocalBox& box, const Disc& d) noexcept;

}  // namespace pp::sim
