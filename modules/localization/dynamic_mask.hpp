// People are not the map: before a scan reaches the localizer, the beams that end on a tracked
// dynamic object (predicted to the scan's instant) are turned into "no return", so a crowd round the
// robot reads as fewer beams, not as a scan that disagrees with the map (which lost the track and
// stopped the robot in the people's way). Static tracks are left alone: a wall seen from a wrong
// pose is a static track and must keep disagreeing. Plain C++, no allocation.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/obstacles.hpp"

namespace pp::localization {

// pose: the laser's pose in the map frame at the scan; margin: metres beyond each object's
// half-diagonal that still count as the object. Returns the beams masked.
uint32_t mask_dynamic_beams(const Pose2& pose, const msgs::Obstacles& obstacles, double margin,
                            msgs::LaserScan& scan) noexcept;

}  // namespace pp::localization
