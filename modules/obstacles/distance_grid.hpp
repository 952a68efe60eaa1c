// A truncated distance field of a set of segments: distance from any point to the nearest segment,
// exact at the cell centres and interpolated between them, capped at `cap`. Built once from the map
// so the per-scan test "is this point on a wall?" is a lookup.
#pragma once

#include <vector>

#include "core/geometry.hpp"

namespace pp::obstacles {

// Bounding box of segments: lo and hi corners. False for no segments.
bool segment_bounds(const std::vector<Segment>& segments, Vec2& lo, Vec2& hi) noexcept;

class DistanceGrid {
 public:
  DistanceGrid() = default;
  // Covers the rectangle [lo, hi].
  DistanceGrid(const std::vector<Segment>& segments, Vec2 lo, Vec2 hi, double resolution, double cap);

  // Distance to the nearest segment (bilinear between cell centres), at most cap.
  // Outside the grid: cap, and *inside = false when given.
  double distance(Vec2 p, bool* inside = nullptr) const noexcept;
  bool contains(Vec2 p) const noexcept;

  double resolution() const noexcept { return resolution_; }
  double cap() const noexcept { return cap_; }
  int rows() const noexcept { return rows_; }
  int cols() const noexcept { return cols_; }
  Vec2 origin() const noexcept { return origin_; }

 private:
  float at(int row, int col) const noexcept { return cells_[static_cast<std::size_t>(row) * cols_ + col]; }

  Vec2 origin_;  // lower-left corner of cell (0, 0)
  double resolution_ = 0.025;
  double cap_ = 0.0;
  int rows_ = 0;
  int cols_ = 0;
  std::vector<float> cells_;  // row-major, value at the cell centre
};

}  // namespace pp::obstacles
