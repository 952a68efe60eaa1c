// An occupancy-grid map as robots make them (ROS map_server format: a YAML file beside a PGM or PNG
// image), held as one state per cell. Every consumer sees a grid map through map::Map: its walls
// are the outline of the occupied cells (grid_outline), so ray casting and distances against them
// are exact against the cells; unknown cells count as occupied for planning (rasterize) and carry
// no expectation for localization (they have no outline).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace pp::map {

enum class CellState : uint8_t { free = 0, occupied = 1, unknown = 2 };

// map_server's interpretation of the image (ROS map_server / nav2 map_io).
enum class GridMode { trinary, scale, raw };

struct OccupancyGrid {
  std::string image;          // the image file, as resolved (for messages and `map show`)
  double resolution = 0.025;  // m per cell
  Pose2 origin;               // the lower-left corner of the image, map frame (x, y, yaw)
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  bool negate = false;
  GridMode mode = GridMode::trinary;
  int rows = 0, cols = 0;
  // Row-major from the bottom row up: cell (row, col) covers local x in [col*res, +res),
  // y in [row*res, +res) in the origin's frame (the image's last line is row 0).
  std::vector<CellState> cells;

  CellState at(int row, int col) const noexcept {
    return cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(col)];
  }
  // The state at a map-frame point; outside the image: unknown.
  CellState state_at(Vec2 p) const noexcept;
  // The map-frame corner of cell (row, col) at local (col*res, row*res).
  Vec2 corner(double row, double col) const noexcept {
    return transform(origin, Vec2{col * resolution, row * resolution});
  }
};

// The outline of the occupied cells: one segment per maximal straight run of cell edges between an
// occupied cell and a free or unknown one (outside the image counts as not occupied). Axis-parallel
// walls give one segment per face; a curve gives its staircase.
std::vector<Segment> grid_outline(const OccupancyGrid& grid);

// The map_server name of a mode ("trinary", "scale", "raw").
const char* mode_name(GridMode mode);

}  // namespace pp::map
