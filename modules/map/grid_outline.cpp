// The outline of a grid's occupied cells as segments, so that every module written for the JSON's
// walls (the simulator's ray caster, the referee's clearance, the likelihood field, the obstacle
// tracker) works on a grid map unchanged and exactly: a beam stops at the first occupied cell's
// edge, and a distance to the outline is the distance to the nearest occupied cell.
#include "map/occupancy_grid.hpp"

namespace pp::map {
namespace {

// -1: the occupied cell is below / left of the edge, +1: above / right, 0: no edge there.
int edge_side(bool before, bool after) { return before == after ? 0 : (before ? -1 : 1); }

}  // namespace

std::vector<Segment> grid_outline(const OccupancyGrid& g) {
  const auto occ = [&g](int r, int c) {
    return r >= 0 && c >= 0 && r < g.rows && c < g.cols && g.at(r, c) == CellState::occupied;
  };
  std::vector<Segment> out;
  // Horizontal edges on line y = r * res, between row r - 1 and row r. A run ends where the edge
  // stops or its occupied side flips, so corners stay corners.
  for (int r = 0; r <= g.rows; ++r) {
    int start = -1, side = 0;
    for (int c = 0; c <= g.cols; ++c) {
      const int s = c < g.cols ? edge_side(occ(r - 1, c), occ(r, c)) : 0;
      if (s != side) {
        if (side != 0) out.push_back({g.corner(r, start), g.corner(r, c)});
        start = c;
        side = s;
      }
    }
  }
  // Vertical edges on line x = c * res, between column c - 1 and column c.
  for (int c = 0; c <= g.cols; ++c) {
    int start = -1, side = 0;
    for (int r = 0; r <= g.rows; ++r) {
      const int s = r < g.rows ? edge_side(occ(r, c - 1), occ(r, c)) : 0;
      if (s != side) {
        if (side != 0) out.push_back({g.corner(start, c), g.corner(r, c)});
        start = r;
        side = s;
      }
    }
  }
  return out;
}

}  // namespace pp::map
