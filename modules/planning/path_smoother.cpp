// Shortcutting with a cost check, per-segment resampling, and constrained smoothing.
#include "planning/path_smoother.hpp"

#include <algorithm>
#include <cmath>

#include "planning/grid_line.hpp"

namespace pp::planning {

PathSmoother::PathSmoother(uint32_t max_input, uint32_t max_output, const SmootherConfig& config)
    : config_(config), max_output_(max_output) {
  vertices_.resize(std::max<uint32_t>(max_input, 2));
  base_cost_.resize(std::max<uint32_t>(max_output, 2) + 1);
}

bool PathSmoother::line_ok(const Costmap& cm, const Traversal& rule, Vec2 a, Vec2 b, double* cost) noexcept {
  bool ok = true;
  double sum = 0.0;
  trace_line(cm.spec(), a, b, [&](int r, int c, double len) {
    if (!in_grid(cm.spec(), r, c)) {
      ok = false;
      return false;
    }
    const uint8_t k = cm.cost(r, c);
    if (!rule.passable(k, r, c)) {
      ok = false;
      return false;
    }
    sum += rule.cost_of(k, len);
    return true;
  });
  if (cost) *cost += sum;
  return ok;
}

uint32_t PathSmoother::resample(const Vec2* v, uint32_t n, double spacing, Vec2* out, uint32_t cap) const noexcept {
  uint32_t k = 0;
  out[k++] = v[0];
  for (uint32_t i = 1; i < n; ++i) {
    const Vec2 d = v[i] - v[i - 1];
    const double len = norm(d);
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9)));
    for (int j = 1; j <= pieces; ++j) {
      if (k >= cap) return cap + 1;  // does not fit
      out[k++] = v[i - 1] + (static_cast<double>(j) / pieces) * d;
    }
  }
  return k;
}

uint32_t PathSmoother::smooth(const Costmap& cm, const Traversal& rule, const Vec2* points, const double* costs,
                              uint32_t n, Vec2* out) noexcept {
  if (n == 0) return 0;
  if (n == 1) {
    out[0] = points[0];
    return 1;
  }
  // 1. Greedy line-of-sight shortcuts: from each anchor, extend while the straight line is passable
  //    and no costlier than the cells it replaces.
  uint32_t nv = 0;
  vertices_[nv++] = points[0];
  uint32_t anchor = 0;
  while (anchor + 1 < n) {
    uint32_t best = anchor + 1;
    for (uint32_t k = anchor + 2; k < n; ++k) {
      double line_cost = 0.0;
      if (!line_ok(cm, rule, points[anchor], points[k], &line_cost)) break;
      if (line_cost > (costs[k] - costs[anchor]) + 1e-9) break;
      best = k;
    }
    vertices_[nv++] = points[best];
    anchor = best;
  }
  // 2. Resample each straight piece (corners stay where the shortcut put them).
  double spacing = config_.spacing;
  uint32_t m = 0;
  for (int attempt = 0; attempt < 16; ++attempt) {
    m = resample(vertices_.data(), nv, spacing, out, max_output_);
    if (m <= max_output_) break;
    spacing *= 1.5;
  }
  if (m > max_output_) {  // cannot happen with sane caps; fall back to the vertices themselves
    m = std::min(nv, max_output_);
    for (uint32_t i = 0; i < m; ++i) out[i] = vertices_[i];
    out[m - 1] = vertices_[nv - 1];
    return m;
  }
  // 3. Smoothing: each interior point moves by the Laplacian and down the cost gradient, only onto
  //    a cell no costlier (within slack) and only if both adjoining lines stay passable.
  const GridSpec& g = cm.spec();
  for (uint32_t i = 0; i < m; ++i) {
    const Cell c = world_to_cell(g, out[i]);
    base_cost_[i] = cm.cost(c.row, c.col);
  }
  for (int it = 0; it < config_.iterations; ++it) {
    for (uint32_t i = 1; i + 1 < m; ++i) {
      const Vec2 p = out[i];
      const Cell c = world_to_cell(g, p);
      const int here = cm.cost(c.row, c.col);
      Vec2 q = p + config_.smooth_weight * (out[i - 1] + out[i + 1] - 2.0 * p);
      if (here > 0 && here < kLethal) {
        const double gx =
            (static_cast<double>(cm.cost(c.row, c.col + 1)) - cm.cost(c.row, c.col - 1)) / (2.0 * kMaxInflated);
        const double gy =
            (static_cast<double>(cm.cost(c.row + 1, c.col)) - cm.cost(c.row - 1, c.col)) / (2.0 * kMaxInflated);
        q = q - (config_.cost_weight * g.resolution) * Vec2{std::clamp(gx, -1.0, 1.0), std::clamp(gy, -1.0, 1.0)};
      }
      const Cell qc = world_to_cell(g, q);
      if (!rule.passable(cm, qc.row, qc.col)) continue;
      if (cm.cost(qc.row, qc.col) > base_cost_[i] + config_.cost_slack) continue;
      if (!line_ok(cm, rule, out[i - 1], q, nullptr) || !line_ok(cm, rule, q, out[i + 1], nullptr)) continue;
      out[i] = q;
    }
  }
  return m;
}

}  // namespace pp::planning
