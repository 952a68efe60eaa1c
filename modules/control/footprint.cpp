// Rectangle distances; the inner loop of every trajectory check, so kept branch-light.
#include "control/footprint.hpp"

#include <algorithm>
#include <cmath>

namespace pp::control {

double Footprint::circumradius() const noexcept {
  const double x = std::max(std::fabs(x_min), std::fabs(x_max));
  const double y = std::max(std::fabs(y_min), std::fabs(y_max));
  return std::hypot(x, y);
}

double distance_to_footprint(const Footprint& f, Vec2 p) noexcept {
  const double dx = std::max({f.x_min - p.x, 0.0, p.x - f.x_max});
  const double dy = std::max({f.y_min - p.y, 0.0, p.y - f.y_max});
  return std::hypot(dx, dy);
}

double footprint_clearance(const Footprint& f, const Pose2& pose, const Vec2* points, uint32_t n, double cap) noexcept {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double best_sq = cap * cap;
  for (uint32_t i = 0; i < n; ++i) {
    const double px = points[i].x - pose.x, py = points[i].y - pose.y;
    const double lx = c * px + s * py, ly = -s * px + c * py;  // into the footprint's frame
    const double dx = std::max(std::max(f.x_min - lx, lx - f.x_max), 0.0);
    const double dy = std::max(std::max(f.y_min - ly, ly - f.y_max), 0.0);
    const double d2 = dx * dx + dy * dy;
    if (d2 < best_sq) {
      best_sq = d2;
      if (d2 == 0.0) break;
    }
  }
  return std::sqrt(best_sq);
}

double footprint_clearance(const Footprint& f, const Pose2& pose, const Vec2* points, const double* offsets, uint32_t n,
                           double cap) noexcept {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double best = cap;
  for (uint32_t i = 0; i < n; ++i) {
    const double px = points[i].x - pose.x, py = points[i].y - pose.y;
    const double lx = c * px + s * py, ly = -s * px + c * py;
    const double dx = std::max(std::max(f.x_min - lx, lx - f.x_max), 0.0);
    const double dy = std::max(std::max(f.y_min - ly, ly - f.y_max), 0.0);
    const double d = offsets[i] + ((dx > 0.0 || dy > 0.0) ? std::sqrt(dx * dx + dy * dy) : 0.0);
    if (d < best) best = d;
  }
  return best;
}

}  // namespace pp::control
