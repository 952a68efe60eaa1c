// The geometry of a planning grid (origin, resolution, size) and the world <-> cell conversions
// every planning file shares, so they all agree on which cell a point falls in.
#pragma once

#include <cmath>

#include "core/geometry.hpp"

namespace pp::planning {

// Cell (row, col) covers x in [origin_x + col*res, +res), y in [origin_y + row*res, +res),
// the same convention as map::Raster. Cells are stored row-major: index = row * cols + col.
struct GridSpec {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 0.05;
  int rows = 0;
  int cols = 0;
};

struct Cell {
  int row = 0;
  int col = 0;
};

inline bool in_grid(const GridSpec& g, int row, int col) noexcept {
  return row >= 0 && col >= 0 && row < g.rows && col < g.cols;
}
inline int cell_index(const GridSpec& g, int row, int col) noexcept { return row * g.cols + col; }
inline Cell world_to_cell(const GridSpec& g, Vec2 p) noexcept {
  return {static_cast<int>(std::floor((p.y - g.origin_y) / g.resolution)),
          static_cast<int>(std::floor((p.x - g.origin_x) / g.resolution))};
}
inline Vec2 cell_centre(const GridSpec& g, int row, int col) noexcept {
  return {g.origin_x + (col + 0.5) * g.resolution, g.origin_y + (row + 0.5) * g.resolution};
}

}  // namespace pp::planning
