// The laser-only missions' own caution near walls, before the safety monitor: slows any motion
// that brings the footprint closer than `slow_distance` to a scan point and stops it at
// `stop_distance`. Motion away from walls is never reduced, nor translation past a point beside the
// band the footprint sweeps.
#pragma once

#include "core/geometry.hpp"
#include "mission/twist.hpp"
#include "sensing/scan_points.hpp"

namespace pp::mission {

struct ClearanceParams {
  double slow_distance = 0.15;  // m from the footprint
  double stop_distance = 0.07;  // m
  double push_speed = 0.05;     // m/s away from a point closer than stop_distance
};

// Distance from p (robot frame) to the footprint rectangle (0 inside) and the closest footprint point.
double footprint_distance(Vec2 p, Vec2* closest = nullptr) noexcept;

// Returns `cmd` with its approaching components scaled down; the nearest footprint-to-point
// distance is written to min_clearance when given.
Twist guard_clearance(const sensing::ScanPoints& scan, Twist cmd, const ClearanceParams& params,
                      double* min_clearance = nullptr) noexcept;

}  // namespace pp::mission
