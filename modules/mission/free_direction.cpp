// Direction choice around obstacles (see free_direction.hpp).
#include "mission/free_direction.hpp"

#include <algorithm>
#include <cmath>

namespace pp::mission {

namespace {

// Directions farther round than this from the robot's x axis are not tried: the laser sees +-2 rad,
// and the footprint's corners need the margin (the escape's look-first bearing, too).
constexpr double kMaxBearing = 1.6;  // rad
constexpr double kStep = 0.1;        // rad between tried directions

}  // namespace

double clear_distance(const sensing::ScanPoints& scan, Vec2 u, double radius, double limit) noexcept {
  double clear = limit;
  for (uint32_t i = 0; i < scan.count; ++i) {
    const Vec2 p = scan.items[i].p;
    const double along = dot(p, u);
    if (along <= 0.0 || along - radius > clear) continue;
    const double across = std::fabs(cross(u, p));
    if (across >= radius) continue;
    clear = std::min(clear, std::max(0.0, along - std::sqrt(radius * radius - across * across)));
  }
  return clear;
}

double FreeDirection::choose(const sensing::ScanPoints& scan, Vec2 want, Vec2& dir) noexcept {
  const double d = norm(want);
  if (d < 1e-9) {
    dir = {1.0, 0.0};
    return 0.0;
  }
  const double need = std::min(d, p_.lookahead);
  const double target = std::atan2(want.y, want.x);
  double best_clear = -1.0;
  Vec2 best{};
  const int n = static_cast<int>(std::ceil(kPi / kStep));
  for (int k = 0; k <= n; ++k) {
    for (int s = 0; s < (k == 0 ? 1 : 2); ++s) {
      const double sign = s == 0 ? side_ : -side_;
      const double a = target + sign * k * kStep;
      if (std::fabs(wrap_angle(a)) > kMaxBearing) continue;
      const Vec2 u{std::cos(a), std::sin(a)};
      const double clear = clear_distance(scan, u, p_.radius, need);
      if (clear >= need - 1e-9) {
        dir = u;
        if (k > 0) side_ = sign;
        return clear;
      }
      if (clear > best_clear) {
        best_clear = clear;
        best = u;
      }
    }
  }
  dir = best;
  return std::max(0.0, best_clear);
}

}  // namespace pp::mission
