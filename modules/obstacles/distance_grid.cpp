// Truncated distance field (see distance_grid.hpp). Each segment updates only the cells within `cap`
// of its bounding box, so building is cheap even at fine resolution.
#include "obstacles/distance_grid.hpp"

#include <algorithm>
#include <cmath>

namespace pp::obstacles {

bool segment_bounds(const std::vector<Segment>& segments, Vec2& lo, Vec2& hi) noexcept {
  if (segments.empty()) return false;
  lo = hi = segments[0].a;
  for (const Segment& s : segments) {
    lo = {std::min({lo.x, s.a.x, s.b.x}), std::min({lo.y, s.a.y, s.b.y})};
    hi = {std::max({hi.x, s.a.x, s.b.x}), std::max({hi.y, s.a.y, s.b.y})};
  }
  return true;
}

DistanceGrid::DistanceGrid(const std::vector<Segment>& segments, Vec2 lo, Vec2 hi, double resolution, double cap)
    : resolution_(resolution), cap_(cap) {
  if (!(resolution > 0.0) || !(hi.x >= lo.x) || !(hi.y >= lo.y)) return;
  origin_ = lo;
  cols_ = static_cast<int>(std::ceil((hi.x - lo.x) / resolution)) + 1;
  rows_ = static_cast<int>(std::ceil((hi.y - lo.y) / resolution)) + 1;
  cells_.assign(static_cast<std::size_t>(rows_) * cols_, static_cast<float>(cap));
  // One cell more than the cap so that interpolation next to the cap edge is right.
  const double reach = cap + resolution;
  for (const Segment& s : segments) {
    const int c0 = std::max(0, static_cast<int>(std::floor((std::min(s.a.x, s.b.x) - reach - origin_.x) / resolution)));
    const int c1 =
        std::min(cols_ - 1, static_cast<int>(std::ceil((std::max(s.a.x, s.b.x) + reach - origin_.x) / resolution)));
    const int r0 = std::max(0, static_cast<int>(std::floor((std::min(s.a.y, s.b.y) - reach - origin_.y) / resolution)));
    const int r1 =
        std::min(rows_ - 1, static_cast<int>(std::ceil((std::max(s.a.y, s.b.y) + reach - origin_.y) / resolution)));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const Vec2 centre{origin_.x + (c + 0.5) * resolution, origin_.y + (r + 0.5) * resolution};
        const float d = static_cast<float>(std::min(cap, pp::distance(centre, s)));
        float& cell = cells_[static_cast<std::size_t>(r) * cols_ + c];
        if (d < cell) cell = d;
      }
    }
  }
}

bool DistanceGrid::contains(Vec2 p) const noexcept {
  const double gx = (p.x - origin_.x) / resolution_, gy = (p.y - origin_.y) / resolution_;
  return rows_ > 0 && gx >= 0.0 && gy >= 0.0 && gx < cols_ && gy < rows_;
}

double DistanceGrid::distance(Vec2 p, bool* inside) const noexcept {
  const bool in = contains(p);
  if (inside) *inside = in;
  if (!in) return cap_;
  // Bilinear between the four surrounding cell centres (clamped at the border).
  const double fx = (p.x - origin_.x) / resolution_ - 0.5, fy = (p.y - origin_.y) / resolution_ - 0.5;
  int c = static_cast<int>(std::floor(fx)), r = static_cast<int>(std::floor(fy));
  double tx = fx - c, ty = fy - r;
  if (c < 0) {
    c = 0;
    tx = 0.0;
  }
  if (r < 0) {
    r = 0;
    ty = 0.0;
  }
  if (c >= cols_ - 1) {
    c = cols_ - 2 < 0 ? 0 : cols_ - 2;
    tx = cols_ > 1 ? 1.0 : 0.0;
  }
  if (r >= rows_ - 1) {
    r = rows_ - 2 < 0 ? 0 : rows_ - 2;
    ty = rows_ > 1 ? 1.0 : 0.0;
  }
  const int c1 = cols_ > 1 ? c + 1 : c, r1 = rows_ > 1 ? r + 1 : r;
  const double d00 = at(r, c), d01 = at(r, c1), d10 = at(r1, c), d11 = at(r1, c1);
  return (1.0 - ty) * ((1.0 - tx) * d00 + tx * d01) + ty * ((1.0 - tx) * d10 + tx * d11);
}

}  // namespace pp::obstacles
