// Masking the beams that end on dynamic objects (see dynamic_mask.hpp).
#include "obstacles/dynamic_mask.hpp"

#include <algorithm>
#include <cmath>

namespace pp::obstacles {

uint32_t mask_dynamic_beams(const Pose2& pose, const msgs::Obstacles& obstacles, double margin, msgs::LaserScan& scan,
                            float fill, double min_speed) noexcept {
  struct Disc {
    Vec2 c;
    double r;
  };
  Disc discs[msgs::Obstacles::kMaxObstacles];
  uint32_t n = 0;
  const double dt = static_cast<double>(scan.header.stamp_ns - obstacles.header.stamp_ns) * 1e-9;
  const double ahead = std::isfinite(dt) ? std::clamp(dt, 0.0, 0.5) : 0.0;  // a stale track is not pushed far
  const uint32_t count = std::min<uint32_t>(obstacles.count, msgs::Obstacles::kMaxObstacles);
  for (uint32_t i = 0; i < count; ++i) {
    const msgs::Obstacle& o = obstacles.items[i];
    if (!o.dynamic || !std::isfinite(o.x) || !std::isfinite(o.y)) continue;
    const Vec2 v = std::isfinite(o.vx) && std::isfinite(o.vy) ? Vec2{o.vx, o.vy} : Vec2{};
    if (norm(v) < min_speed) continue;
    discs[n++] = {Vec2{o.x, o.y} + ahead * v, 0.5 * std::hypot(o.length, o.width) + margin};
  }
  if (n == 0) return 0;
  uint32_t masked = 0;
  const uint32_t beams = std::min<uint32_t>(scan.count, msgs::LaserScan::kMaxBeams);
  for (uint32_t i = 0; i < beams; ++i) {
    const float r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    const double a = pose.theta + scan.angle_min + i * scan.angle_increment;
    const Vec2 end = position(pose) + static_cast<double>(r) * Vec2{std::cos(a), std::sin(a)};
    for (uint32_t k = 0; k < n; ++k) {
      if (norm(end - discs[k].c) <= discs[k].r) {
        scan.ranges[i] = fill;
        ++masked;
        break;
      }
    }
  }
  return masked;
}

}  // namespace pp::obstacles
