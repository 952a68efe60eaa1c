// A plain ray caster: nearest wall hit per beam, a fixed LCG for the noise (reproducible).
#include "bench/synthetic_scans.hpp"

#include <algorithm>
#include <cmath>

#include "core/robot.hpp"

namespace pp::bench {

std::vector<Segment> room(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
}

std::vector<msgs::LaserScan> cast_scans(const std::vector<Segment>& walls, int n) {
  std::vector<msgs::LaserScan> scans(static_cast<std::size_t>(std::max(n, 1)));
  uint32_t rng = 1;
  for (auto& s : scans) {
    msgs::set_pico_geometry(s);
    for (uint32_t i = 0; i < s.count; ++i) {
      const double a = s.angle_min + i * s.angle_increment;
      const Vec2 d{std::cos(a), std::sin(a)};
      double best = 1e9;
      for (const Segment& w : walls) {
        const Vec2 e = w.b - w.a;
        const double den = cross(d, e);
        if (std::fabs(den) < 1e-12) continue;
        const double t = cross(w.a, e) / den;  // along the ray
        const double u = cross(w.a, d) / den;  // along the wall
        if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
      }
      rng = rng * 1664525u + 1013904223u;
      const double noise = 0.01 * ((rng >> 8) * (2.0 / 16777216.0) - 1.0);
      s.ranges[i] = best <= robot::kLaserRangeMax ? static_cast<float>(best + noise) : 0.0f;
    }
  }
  return scans;
}

}  // namespace pp::bench
