// Which cells a planned path may cross and what crossing them costs. The planner, the smoother and
// the path check use this one rule so a path the planner accepts is never refused by the others.
#pragma once

#include <cstdint>

#include "planning/costmap.hpp"

namespace pp::planning {

struct Traversal {
  double cost_weight = 3.0;  // a cell at kMaxInflated costs (1 + cost_weight) times its length
  // When the robot starts too close to something (a lethal cell), it must still be able to leave:
  // lethal (not occupied) cells within escape_cells of the start cell are then passable.
  bool escape = false;
  int start_row = 0;
  int start_col = 0;
  int escape_cells_sq = 0;

  bool passable(uint8_t cost, int row, int col) const noexcept {
    if (cost < kLethal) return true;
    if (!escape) return false;
    if (row == start_row && col == start_col) return true;
    if (cost != kLethal) return false;
    const int dr = row - start_row, dc = col - start_col;
    return dr * dr + dc * dc <= escape_cells_sq;
  }
  bool passable(const Costmap& cm, int row, int col) const noexcept {
    return in_grid(cm.spec(), row, col) && passable(cm.cost(row, col), row, col);
  }
  // Cost of moving `length` metres through a cell of this cost.
  double cost_of(uint8_t cost, double length) const noexcept {
    const double c = cost > kLethal ? kLethal : cost;
    return length * (1.0 + cost_weight * c / kMaxInflated);
  }
};

}  // namespace pp::planning
