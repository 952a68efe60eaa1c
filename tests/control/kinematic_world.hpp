// Test helper: a world of wall segments, an ideal laser (1000 beams, +-2 rad) casting into it,
// the exact clearance of the robot's rectangle to the walls, and a kinematic base that applies
// each command for one cycle (as the original simulator did).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "control/footprint.hpp"
#include "control/twist.hpp"
#include "core/geometry.hpp"
#include "core/robot.hpp"

namespace pp::testing {

struct KinematicWorld {
  std::vector<Segment> walls;
  double noise = 0.0;  // uniform +- noise on ranges (m)
  std::mt19937 rng{7};

  // Laser returns in the robot frame.
  uint32_t scan(const Pose2& pose, Vec2* out, uint32_t max) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    uint32_t k = 0;
    for (int i = 0; i < robot::kLaserBeams && k < max; ++i) {
      const double a = robot::kLaserAngleMin + i * robot::kLaserAngleIncrement;
      const Vec2 d{std::cos(pose.theta + a), std::sin(pose.theta + a)};
      double best = robot::kLaserRangeMax + 1.0;
      for (const Segment& s : walls) {
        const Vec2 e = s.b - s.a;
        const double den = cross(d, e);
        if (std::fabs(den) < 1e-12) continue;
        const Vec2 w = s.a - position(pose);
        const double t = cross(w, e) / den;   // along the beam
        const double u2 = cross(w, d) / den;  // along the segment
        if (t > 0.0 && u2 >= 0.0 && u2 <= 1.0) best = std::min(best, t);
      }
      if (best > robot::kLaserRangeMax) continue;
      const double r = best + (noise > 0.0 ? noise * u(rng) : 0.0);
      out[k++] = {r * std::cos(a), r * std::sin(a)};
    }
    return k;
  }

  // Exact distance from the footprint at pose to the nearest wall (0 when touching).
  double clearance(const Pose2& pose, const control::Footprint& f = {}) const {
    double best = 1e9;
    const Pose2 inv = inverse(pose);
    const Vec2 c[4] = {{f.x_min, f.y_min}, {f.x_max, f.y_min}, {f.x_max, f.y_max}, {f.x_min, f.y_max}};
    for (const Segment& s : walls) {
      const Segment l{transform(inv, s.a), transform(inv, s.b)};
      if (segments_cross(l, {c[0], c[2]}) || segments_cross(l, {c[1], c[3]})) return 0.0;
      double d = std::min(control::distance_to_footprint(f, l.a), control::distance_to_footprint(f, l.b));
      for (const Vec2& q : c) d = std::min(d, distance(q, l));
      for (int k = 0; k < 4; ++k) {
        if (segments_cross(l, {c[k], c[(k + 1) % 4]})) d = 0.0;
      }
      best = std::min(best, d);
    }
    return best;
  }

  static bool segments_cross(const Segment& p, const Segment& q) {
    const double d1 = cross(p.b - p.a, q.a - p.a), d2 = cross(p.b - p.a, q.b - p.a);
    const double d3 = cross(q.b - q.a, p.a - q.a), d4 = cross(q.b - q.a, p.b - q.a);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
  }
};

// One cycle of the ideal holonomic base.
inline Pose2 advance(const Pose2& pose, const control::Twist& cmd, double dt) {
  return compose(pose, control::integrate_twist(cmd, dt));
}

}  // namespace pp::testing
