// People are not the map: the beams that end on a tracked dynamic object (predicted to the scan's
// instant) are rewritten. Before a scan reaches the localizer they become "no return", so a crowd
// round the robot reads as fewer beams, not as a scan that disagrees with the map (which lost the
// track and stopped the robot in the people's way). Before control remembers the scan for its blind
// side they become NaN, "nothing known": a person who walked past is not left behind the robot as a
// wall (the tracker predicts where the person went), and what the person hides is not forgotten.
// Static tracks are left alone: a wall seen from a wrong pose is a static track and must keep
// disagreeing. Plain C++, no allocation.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/obstacles.hpp"

namespace pp::obstacles {

// pose: the laser's pose in the map frame at the scan; margin: metres beyond each object's
// half-diagonal that still count as the object; fill: the range written into a masked beam (0, below
// range_min: "no return"; NaN: "nothing known"); min_speed: slower dynamic objects are kept (m/s).
// Returns the beams masked.
uint32_t mask_dynamic_beams(const Pose2& pose, const msgs::Obstacles& obstacles, double margin, msgs::LaserScan& scan,
                            float fill = 0.0f, double min_speed = 0.0) noexcept;

}  // namespace pp::obstacles
