// Exact traversal of the grid cells a straight line crosses (Amanatides-Woo), with the length of
// line inside each cell. Shared by ray-trace clearing, shortcut cost checks and path checks, so a
// line "passes" a cell in exactly the same way everywhere.
#pragma once

#include <cmath>
#include <limits>

#include "planning/grid_spec.hpp"

namespace pp::planning {

// Calls visit(row, col, length_m) for every cell from a's cell to b's cell in order, including
// cells only touched at a corner (length 0), which keeps collision checks conservative. Cells may
// lie outside the grid: the visitor decides. visit returns false to stop early.
template <typename Visit>
void trace_line(const GridSpec& g, Vec2 a, Vec2 b, Visit&& visit) noexcept {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double ax = (a.x - g.origin_x) / g.resolution, ay = (a.y - g.origin_y) / g.resolution;
  const double bx = (b.x - g.origin_x) / g.resolution, by = (b.y - g.origin_y) / g.resolution;
  int col = static_cast<int>(std::floor(ax)), row = static_cast<int>(std::floor(ay));
  const int end_col = static_cast<int>(std::floor(bx)), end_row = static_cast<int>(std::floor(by));
  const double dx = bx - ax, dy = by - ay;
  const double total = std::hypot(dx, dy) * g.resolution;
  const int sx = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int sy = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  const double tdx = sx != 0 ? 1.0 / std::fabs(dx) : kInf;
  const double tdy = sy != 0 ? 1.0 / std::fabs(dy) : kInf;
  double tmx = sx > 0 ? (col + 1 - ax) / dx : (sx < 0 ? (ax - col) / -dx : kInf);
  double tmy = sy > 0 ? (row + 1 - ay) / dy : (sy < 0 ? (ay - row) / -dy : kInf);
  double t = 0.0;
  // Bounded: each step moves one cell towards the end cell.
  const int max_steps = std::abs(end_col - col) + std::abs(end_row - row) + 2;
  for (int step = 0; step <= max_steps; ++step) {
    const bool at_end = (row == end_row && col == end_col);
    double t_next = tmx < tmy ? tmx : tmy;
    if (at_end || t_next > 1.0) t_next = 1.0;
    if (!visit(row, col, (t_next - t) * total)) return;
    if (at_end || t_next >= 1.0) return;
    t = t_next;
    if (tmx < tmy) {
      col += sx;
      tmx += tdx;
    } else {
      row += sy;
      tmy += tdy;
    }
  }
}

}  // namespace pp::planning
