// Laser returns as points in the robot frame (the laser sits at the base centre), dropping beams
// with no return: a range below range_min or above range_max is "nothing seen", never an obstacle.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "msgs/laser_scan.hpp"

namespace pp::control {

// Writes at most max points; returns how many. Points come out in beam order.
uint32_t scan_to_points(const msgs::LaserScan& scan, Vec2* out, uint32_t max) noexcept;

}  // namespace pp::control
