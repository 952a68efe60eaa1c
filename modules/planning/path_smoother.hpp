// Turns the raw A* cell path into a short, smooth polyline without making it costlier or less safe:
// line-of-sight shortcuts accepted only when their traversal cost is no higher than the cells they
// replace, resampling at a fixed spacing, then a few iterations of smoothing (Laplacian plus a pull
// down the cost gradient) that never moves a point onto a costlier or impassable cell.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "planning/costmap.hpp"
#include "planning/traversal.hpp"

namespace pp::planning {

struct SmootherConfig {
  double spacing = 0.10;  // m between output points (grown when the path would exceed the cap)
  int iterations = 12;
  double smooth_weight = 0.3;  // Laplacian step
  double cost_weight = 0.5;    // step down the cost gradient, in cells per unit normalised gradient
  int cost_slack = 8;          // a moved point may be at most this much costlier than before
};

class PathSmoother {
 public:
  PathSmoother(uint32_t max_input, uint32_t max_output, const SmootherConfig& config = {});

  // points[0..n) with cumulative traversal cost costs[i] from points[0]; writes at most max_output
  // points (first and last kept exactly) and returns how many.
  uint32_t smooth(const Costmap& cm, const Traversal& rule, const Vec2* points, const double* costs, uint32_t n,
                  Vec2* out) noexcept;

  // True when the straight line a-b crosses only passable cells; adds its traversal cost to *cost.
  static bool line_ok(const Costmap& cm, const Traversal& rule, Vec2 a, Vec2 b, double* cost) noexcept;

 private:
  uint32_t resample(const Vec2* vertices, uint32_t n, double spacing, Vec2* out, uint32_t cap) const noexcept;

  SmootherConfig config_;
  uint32_t max_output_;
  std::vector<Vec2> vertices_;
  std::vector<int> base_cost_;  // cost under each point before smoothing
};

}  // namespace pp::planning
