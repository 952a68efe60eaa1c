// Small-motion clearance checks against the laser points, by sampling the motion.
#include "control/clear_motion.hpp"

#include <algorithm>
#include <cmath>

namespace pp::control {

bool ClearMotion::pose_clear(const Pose2& pose) const noexcept {
  double now = 1.0, then = 1.0;
  for (uint32_t i = 0; points && i < point_count; ++i) {
    const Vec2 p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const double d0 = distance_to_footprint(footprint, p);
    if (d0 <= 0.0) continue;
    now = std::min(now, d0);
    then = std::min(then, footprint_clearance(footprint, pose, &p, 1, 1.0));
  }
  return then >= std::min(stop_clearance, now) - 1e-3;  // 1 mm: the same wall, sampled differently
}

bool ClearMotion::rotation_clear(double direction, double look) const noexcept {
  for (double a = 0.05; a <= look + 1e-9; a += 0.05) {
    if (!pose_clear({0.0, 0.0, direction * a})) return false;
  }
  return true;
}

bool ClearMotion::straight_clear(Vec2 dir, double distance) const noexcept {
  for (double s = 0.005; s <= distance + 1e-9; s += 0.005) {
    if (!pose_clear({s * dir.x, s * dir.y, 0.0})) return false;
  }
  return true;
}

bool ClearMotion::nearest_point(bool front_only, Vec2* nearest) const noexcept {
  bool found = false;
  double best_d = 1e300;
  for (uint32_t i = 0; points && i < point_count; ++i) {
    const Vec2 p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (front_only && std::fabs(std::atan2(p.y, p.x)) > 0.8) continue;
    const double d = distance_to_footprint(footprint, p);
    if (d < best_d) {
      best_d = d;
      *nearest = p;
      found = true;
    }
  }
  return found;
}

}  // namespace pp::control
