// Front line check (see front_line_check.hpp).
#include "sensing/front_line_check.hpp"

#include <cmath>

namespace pp::sensing {

FrontLine front_line_check(const Lines& lines, const FrontLineParams& params) noexcept {
  FrontLine best;
  const uint32_t n = lines.count < Lines::kCapacity ? lines.count : Lines::kCapacity;
  for (uint32_t i = 0; i < n; ++i) {
    const Line& l = lines.items[i];
    // r >= 0, so a line ahead has its normal pointing forward (alpha near 0).
    const double angle_error = wrap_angle(l.alpha);
    if (std::fabs(angle_error) > params.angle_tolerance) continue;
    const double c = std::cos(l.alpha);
    if (c <= 1e-6) continue;
    const double distance = l.r / c;  // where the line crosses the x axis
    if (distance > params.max_distance) continue;
    // The segment itself (not only its infinite line) must span the x axis by the half width.
    const double half_width = params.min_half_width > 0.0 ? params.min_half_width : 0.0;
    const double lo = std::fmin(l.a.y, l.b.y), hi = std::fmax(l.a.y, l.b.y);
    if (lo > -half_width || hi < half_width) continue;
    if (!best.found || distance < best.distance) {
      best.found = true;
      best.index = static_cast<int>(i);
      best.distance = distance;
      best.angle_error = angle_error;
    }
  }
  return best;
}

FrontLine front_line_check(const Lines& lines, double max_distance, double angle_tolerance,
                           double min_half_width) noexcept {
  FrontLineParams p;
  p.max_distance = max_distance;
  p.angle_tolerance = angle_tolerance;
  p.min_half_width = min_half_width;
  return front_line_check(lines, p);
}

}  // namespace pp::sensing
