// Polar to Cartesian with the no-return rule.
#include "control/scan_points.hpp"

#include <algorithm>
#include <cmath>

namespace pp::control {

uint32_t scan_to_points(const msgs::LaserScan& scan, Vec2* out, uint32_t max) noexcept {
  const uint32_t n = std::min<uint32_t>(scan.count, msgs::LaserScan::kMaxBeams);
  uint32_t k = 0;
  for (uint32_t i = 0; i < n && k < max; ++i) {
    const float r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    const double a = scan.angle_min + i * scan.angle_increment;
    out[k++] = {r * std::cos(a), r * std::sin(a)};
  }
  return k;
}

}  // namespace pp::control
