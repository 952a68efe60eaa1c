// Point look-up in an occupancy grid (the map frame to the image's cells) and the mode names.
#include "map/occupancy_grid.hpp"

#include <cmath>

namespace pp::map {

CellState OccupancyGrid::state_at(Vec2 p) const noexcept {
  const Vec2 local = rotate(p - position(origin), -origin.theta);
  const double fc = local.x / resolution, fr = local.y / resolution;
  if (!(fc >= 0.0 && fr >= 0.0 && fc < cols && fr < rows)) return CellState::unknown;
  return at(static_cast<int>(fr), static_cast<int>(fc));
}

const char* mode_name(GridMode mode) {
  switch (mode) {
    case GridMode::trinary:
      return "trinary";
    case GridMode::scale:
      return "scale";
    case GridMode::raw:
      return "raw";
  }
  return "trinary";
}

}  // namespace pp::map
