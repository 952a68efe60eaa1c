// Grid build (each segment goes into every cell its line passes, tested exactly against the cell
// box) and the beam traversal (Amanatides-Woo): cells are visited in the order the ray enters them,
// and the walk stops once the best hit lies inside the cells already visited.
#include "sim/segment_grid.hpp"

#include <algorithm>
#include <cmath>

#include "sim/ray.hpp"
#include "sim/shapes.hpp"

namespace pp::sim {

void SegmentGrid::build(const std::vector<Segment>& segments, double cell_m, double padding_m) {
  segments_ = segments;
  edges_.clear();
  for (const Segment& s : segments_) edges_.push_back(s.b - s.a);
  cell_ = cell_m;
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  if (!segments_.empty()) {
    min_x = max_x = segments_[0].a.x;
    min_y = max_y = segments_[0].a.y;
  }
  for (const Segment& s : segments_)
    for (const Vec2& p : {s.a, s.b}) {
      min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
    }
  x0_ = min_x - padding_m;
  y0_ = min_y - padding_m;
  cols_ = std::max(1, static_cast<int>(std::ceil((max_x + padding_m - x0_) / cell_)));
  rows_ = std::max(1, static_cast<int>(std::ceil((max_y + padding_m - y0_) / cell_)));

  std::vector<std::vector<uint32_t>> buckets(static_cast<size_t>(rows_) * cols_);
  const double eps = 1e-9;  // a segment on a cell border goes into both cells
  const LocalBox grow{-eps, cell_ + eps, -eps, cell_ + eps};
  for (size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    const int c0 = clamp_col(std::min(s.a.x, s.b.x) - eps), c1 = clamp_col(std::max(s.a.x, s.b.x) + eps);
    const int r0 = clamp_row(std::min(s.a.y, s.b.y) - eps), r1 = clamp_row(std::max(s.a.y, s.b.y) + eps);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const Pose2 cell_origin{x0_ + c * cell_, y0_ + r * cell_, 0.0};
        if (box_overlaps_segment(cell_origin, grow, s))
          buckets[static_cast<size_t>(r) * cols_ + c].push_back(static_cast<uint32_t>(i));
      }
  }
  cell_start_.assign(buckets.size() + 1, 0);
  cell_items_.clear();
  for (size_t k = 0; k < buckets.size(); ++k) {
    cell_start_[k] = static_cast<uint32_t>(cell_items_.size());
    cell_items_.insert(cell_items_.end(), buckets[k].begin(), buckets[k].end());
  }
  cell_start_[buckets.size()] = static_cast<uint32_t>(cell_items_.size());
  stamps_.assign(segments_.size(), 0);
  stamp_ = 0;
}

int SegmentGrid::clamp_col(double x) const noexcept {
  const double c = std::floor((x - x0_) / cell_);
  return c < 0.0 ? 0 : (c >= cols_ ? cols_ - 1 : static_cast<int>(c));
}

int SegmentGrid::clamp_row(double y) const noexcept {
  const double r = std::floor((y - y0_) / cell_);
  return r < 0.0 ? 0 : (r >= rows_ ? rows_ - 1 : static_cast<int>(r));
}

uint32_t SegmentGrid::next_stamp() const noexcept {
  if (++stamp_ == 0) {  // wrapped: forget every mark
    std::fill(stamps_.begin(), stamps_.end(), 0u);
    stamp_ = 1;
  }
  return stamp_;
}

double SegmentGrid::cast(Vec2 o, Vec2 d, double max_range) const noexcept {
  if (segments_.empty()) return INFINITY;
  // Enter the grid box (the origin may be outside it).
  const double x1 = x0_ + cols_ * cell_, y1 = y0_ + rows_ * cell_;
  double t_enter = 0.0, t_leave = max_range;
  const double lo[2] = {x0_, y0_}, hi[2] = {x1, y1}, oo[2] = {o.x, o.y}, dd[2] = {d.x, d.y};
  for (int k = 0; k < 2; ++k) {
    if (dd[k] == 0.0) {
      if (oo[k] < lo[k] || oo[k] > hi[k]) return INFINITY;
      continue;
    }
    double ta = (lo[k] - oo[k]) / dd[k], tb = (hi[k] - oo[k]) / dd[k];
    if (ta > tb) std::swap(ta, tb);
    t_enter = std::max(t_enter, ta);
    t_leave = std::min(t_leave, tb);
  }
  if (t_enter > t_leave) return INFINITY;

  const Vec2 p = o + t_enter * d;
  int col = clamp_col(p.x), row = clamp_row(p.y);
  const int step_c = d.x > 0.0 ? 1 : (d.x < 0.0 ? -1 : 0);
  const int step_r = d.y > 0.0 ? 1 : (d.y < 0.0 ? -1 : 0);
  double t_next_c = step_c > 0   ? (x0_ + (col + 1) * cell_ - o.x) / d.x
                    : step_c < 0 ? (x0_ + col * cell_ - o.x) / d.x
                                 : INFINITY;
  double t_next_r = step_r > 0   ? (y0_ + (row + 1) * cell_ - o.y) / d.y
                    : step_r < 0 ? (y0_ + row * cell_ - o.y) / d.y
                                 : INFINITY;
  const double dt_c = step_c != 0 ? cell_ / std::abs(d.x) : INFINITY;
  const double dt_r = step_r != 0 ? cell_ / std::abs(d.y) : INFINITY;

  const uint32_t stamp = next_stamp();
  double best = INFINITY;
  for (;;) {
    const int cell = row * cols_ + col;
    for (uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const uint32_t s = cell_items_[k];
      if (stamps_[s] == stamp) continue;
      stamps_[s] = stamp;
      const double t = ray_segment(o, d, segments_[s].a, edges_[s]);
      if (t < best) best = t;
    }
    const double t_exit = std::min(t_next_c, t_next_r);
    if (best <= t_exit || t_exit > max_range) break;
    if (t_next_c < t_next_r) {
      col += step_c;
      if (col < 0 || col >= cols_) break;
      t_next_c += dt_c;
    } else {
      row += step_r;
      if (row < 0 || row >= rows_) break;
      t_next_r += dt_r;
    }
  }
  return best <= max_range ? best : INFINITY;
}

}  // namespace pp::sim
