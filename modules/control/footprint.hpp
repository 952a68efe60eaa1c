// The robot's rectangular footprint and exact point-to-rectangle distances: the clearance every
// control decision is judged by (the 5 cm rule is about the body, not a circle around it).
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "core/robot.hpp"

namespace pp::control {

struct Footprint {
  double x_min = robot::kFootprintXMin;
  double x_max = robot::kFootprintXMax;
  double y_min = robot::kFootprintYMin;
  double y_max = robot::kFootprintYMax;
  // Largest distance of a footprint corner from the base centre.
  double circumradius() const noexcept;
};

// Distance from p (robot frame) to the footprint; 0 when inside.
double distance_to_footprint(const Footprint& f, Vec2 p) noexcept;

// Smallest distance from the footprint placed at `pose` to any of the points (both in the same
// frame), but at most cap (points farther than cap do not matter to the caller).
double footprint_clearance(const Footprint& f, const Pose2& pose, const Vec2* points, uint32_t n, double cap) noexcept;

// As footprint_clearance, with each point's distance increased by offsets[i].
double footprint_clearance(const Footprint& f, const Pose2& pose, const Vec2* points, const double* offsets, uint32_t n,
                           double cap) noexcept;

}  // namespace pp::control
