// A uniform grid over the static segments (walls, cabinet sides) so that a laser beam or a
// footprint query tests only the segments in the cells it passes. Built once; queries allocate
// nothing. Not thread-safe: queries mark visited segments in a shared stamp array.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"

namespace pp::sim {

class SegmentGrid {
 public:
  // Covers the segments' bounding box plus `padding_m`; cell size `cell_m` > 0.
  void build(const std::vector<Segment>& segments, double cell_m, double padding_m);

  // Distance to the first segment along the ray (unit direction d), +inf if none within max_range.
  double cast(Vec2 o, Vec2 d, double max_range) const noexcept;

  // Calls f(index) once for every segment stored in a cell overlapping [lo, hi].
  template <typename F>
  void for_each_near(Vec2 lo, Vec2 hi, F&& f) const noexcept {
    if (cols_ == 0) return;
    const int c0 = clamp_col(lo.x), c1 = clamp_col(hi.x), r0 = clamp_row(lo.y), r1 = clamp_row(hi.y);
    const uint32_t stamp = next_stamp();
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const int cell = r * cols_ + c;
        for (uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const uint32_t s = cell_items_[k];
          if (stamps_[s] == stamp) continue;
          stamps_[s] = stamp;
          f(static_cast<int>(s));
        }
      }
  }

  const std::vector<Segment>& segments() const noexcept { return segments_; }
  int rows() const noexcept { return rows_; }
  int cols() const noexcept { return cols_; }

 private:
  int clamp_col(double x) const noexcept;
  int clamp_row(double y) const noexcept;
  uint32_t next_stamp() const noexcept;

  std::vector<Segment> segments_;
  std::vector<Vec2> edges_;  // b - a per segment
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  int rows_ = 0, cols_ = 0;
  std::vector<uint32_t> cell_start_;  // CSR: items of cell i are cell_items_[cell_start_[i] .. [i+1])
  std::vector<uint32_t> cell_items_;
  mutable std::vector<uint32_t> stamps_;
  mutable uint32_t stamp_ = 0;
};

}  // namespace pp::sim
