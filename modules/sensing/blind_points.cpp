// Segment sampling clipped to the sector's disc, and the bearing filter.
#include "sensing/blind_points.hpp"

#include <algorithm>
#include <cmath>

namespace pp::sensing {

uint32_t append_blind_points(const Pose2& pose, const BlindSector& sector, const Segment* segments, uint32_t n_segments,
                             const Vec2* map_points, uint32_t n_points, Vec2* out, uint32_t* count,
                             uint32_t max) noexcept {
  const uint32_t start = *count;
  const Vec2 c = position(pose);
  const double cs = std::cos(pose.theta), sn = std::sin(pose.theta);
  const double r2 = sector.radius * sector.radius;
  auto add = [&](Vec2 map_point) {
    if (*count >= max) return;
    const double dx = map_point.x - c.x, dy = map_point.y - c.y;
    if (dx * dx + dy * dy > r2) return;  // the cheap test first: most points are far
    const Vec2 q{cs * dx + sn * dy, -sn * dx + cs * dy};
    if (std::fabs(std::atan2(q.y, q.x)) <= sector.min_bearing) return;
    out[(*count)++] = q;
  };
  for (uint32_t i = 0; i < n_segments && *count < max; ++i) {
    const Segment& s = segments[i];
    if (distance(c, s) > sector.radius) continue;
    // The part of the segment inside the disc: parameters where |a + t (b - a) - c| = radius.
    const Vec2 d = s.b - s.a, f = s.a - c;
    const double A = dot(d, d), B = 2.0 * dot(f, d), C = dot(f, f) - sector.radius * sector.radius;
    if (A <= 0.0) {
      add(s.a);
      continue;
    }
    const double disc = std::sqrt(std::max(0.0, B * B - 4.0 * A * C));
    const double t0 = std::max(0.0, (-B - disc) / (2.0 * A)), t1 = std::min(1.0, (-B + disc) / (2.0 * A));
    const double len = (t1 - t0) * std::sqrt(A);
    const int n = std::max(1, static_cast<int>(std::ceil(len / sector.spacing)));
    for (int k = 0; k <= n; ++k) add(s.a + (t0 + (t1 - t0) * k / n) * d);
  }
  for (uint32_t i = 0; i < n_points; ++i) add(map_points[i]);
  return *count - start;
}

}  // namespace pp::sensing
