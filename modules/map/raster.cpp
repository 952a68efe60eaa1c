// Occupancy raster of the map's segments. Every cell a segment passes through is marked (exact grid
// traversal rather than sampling), so a thin wall can never fall between samples and leak.
#include <cmath>
#include <cstdlib>

#include "map/map.hpp"

namespace pp::map {
namespace {

// A coordinate this close below a cell boundary (in cells) counts as on it: 0.3 / 0.1 is
// 2.9999999999999996 in doubles but means cell 3.
constexpr double kBoundaryTolerance = 1e-9;

int cell_count(double extent, double resolution) {
  return static_cast<int>(std::floor(extent / resolution + kBoundaryTolerance)) + 1;
}

}  // namespace

int cell_of(double coordinate, double origin, double resolution) {
  return static_cast<int>(std::floor((coordinate - origin) / resolution + kBoundaryTolerance));
}

void rasterize_segment(Raster& raster, const Segment& s) {
  const double res = raster.resolution;
  // Positions in cell units.
  const double fx0 = (s.a.x - raster.origin_x) / res, fy0 = (s.a.y - raster.origin_y) / res;
  const double fx1 = (s.b.x - raster.origin_x) / res, fy1 = (s.b.y - raster.origin_y) / res;
  int col = cell_of(s.a.x, raster.origin_x, res), row = cell_of(s.a.y, raster.origin_y, res);
  const int end_col = cell_of(s.b.x, raster.origin_x, res), end_row = cell_of(s.b.y, raster.origin_y, res);
  const double dx = fx1 - fx0, dy = fy1 - fy0;
  const int step_x = end_col > col ? 1 : -1, step_y = end_row > row ? 1 : -1;
  int left_x = std::abs(end_col - col), left_y = std::abs(end_row - row);
  // Parameter t in [0, 1] along the segment at which the next column / row boundary is crossed.
  const double inf = 1e300;
  double t_max_x = inf, t_delta_x = inf, t_max_y = inf, t_delta_y = inf;
  if (dx != 0.0) {
    const double next = step_x > 0 ? col + 1 : col;
    t_max_x = (next - fx0) / dx;
    t_delta_x = 1.0 / std::abs(dx);
  }
  if (dy != 0.0) {
    const double next = step_y > 0 ? row + 1 : row;
    t_max_y = (next - fy0) / dy;
    t_delta_y = 1.0 / std::abs(dy);
  }
  auto mark = [&raster](int r, int c) {
    if (r >= 0 && r < raster.rows && c >= 0 && c < raster.cols) {
      raster.cells[static_cast<std::size_t>(r) * static_cast<std::size_t>(raster.cols) + static_cast<std::size_t>(c)] =
          1;
    }
  };
  mark(row, col);
  // Exactly left_x + left_y steps lead from the first cell to the last one.
  while (left_x + left_y > 0) {
    if (left_x > 0 && (left_y == 0 || t_max_x < t_max_y)) {
      col += step_x;
      t_max_x += t_delta_x;
      --left_x;
    } else {
      row += step_y;
      t_max_y += t_delta_y;
      --left_y;
    }
    mark(row, col);
  }
}

Raster rasterize(const Map& map, double resolution_m, double padding_m, bool include_doors) {
  Raster r;
  r.resolution = resolution_m;
  r.origin_x = map.bounds.min_x - padding_m;
  r.origin_y = map.bounds.min_y - padding_m;
  r.cols = cell_count(map.bounds.max_x - map.bounds.min_x + 2.0 * padding_m, resolution_m);
  r.rows = cell_count(map.bounds.max_y - map.bounds.min_y + 2.0 * padding_m, resolution_m);
  r.cells.assign(static_cast<std::size_t>(r.rows) * static_cast<std::size_t>(r.cols), 0);
  for (const Segment& s : static_segments(map)) rasterize_segment(r, s);
  if (map.grid) {
    for (int row = 0; row < r.rows; ++row)
      for (int col = 0; col < r.cols; ++col) {
        const Vec2 centre{r.origin_x + (col + 0.5) * resolution_m, r.origin_y + (row + 0.5) * resolution_m};
        if (map.grid->state_at(centre) != CellState::free)
          r.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(r.cols) + static_cast<std::size_t>(col)] = 1;
      }
  }
  if (include_doors) {
    for (const Polygon& door : map.doors) {
      for (const Segment& s : door.sides) rasterize_segment(r, s);
    }
  }
  return r;
}

}  // namespace pp::map
