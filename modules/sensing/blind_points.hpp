// The laser sees +-2 rad; behind the robot it is blind. These helpers supply stand-in points for
// that sector from memory: exact points on the known map's segments (rasterised cells would put a
// wall up to 3.5 cm too far) and remembered obstacle cells (the costmap's obstacle layer). The
// local planner and the recovery supervisor treat them like laser points.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"

namespace pp::sensing {

struct BlindSector {
  double radius = 0.8;       // m around the robot
  double min_bearing = 1.9;  // rad: only points at |bearing| beyond this (robot frame) are added
  double spacing = 0.01;     // m between points sampled on segments
};

// Appends to out[*count..max) the robot-frame points of the map-frame segments and map-frame
// points that lie within the blind sector of the robot at `pose`. Returns how many were added.
uint32_t append_blind_points(const Pose2& pose, const BlindSector& sector, const Segment* segments, uint32_t n_segments,
                             const Vec2* map_points, uint32_t n_points, Vec2* out, uint32_t* count,
                             uint32_t max) noexcept;

}  // namespace pp::sensing
