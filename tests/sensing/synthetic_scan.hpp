// Test support: synthetic 1000-beam PICO scans by ray casting against segments, with deterministic
// uniform range noise. A beam that hits nothing within range_max returns 0, as the course's simulator.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/robot.hpp"
#include "msgs/laser_scan.hpp"

namespace pp::test {

// Deterministic uniform noise source (a 64-bit LCG), so every test run sees the same scans.
class Noise {
 public:
  explicit Noise(uint64_t seed) : state_(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  double uniform(double half_width) {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state_ >> 11) / static_cast<double>(1ULL << 53);
    return (2.0 * u - 1.0) * half_width;
  }

 private:
  uint64_t state_;
};

// Distance along the ray from o in unit direction d to segment s, or a negative value for no hit.
inline double ray_hit(Vec2 o, Vec2 d, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double den = cross(d, e);
  if (std::fabs(den) < 1e-12) return -1.0;
  const Vec2 ao = s.a - o;
  const double t = cross(ao, e) / den;
  const double u = cross(ao, d) / den;
  if (t <= 1e-9 || u < 0.0 || u > 1.0) return -1.0;
  return t;
}

inline double cast_ray(Vec2 o, Vec2 d, const std::vector<Segment>& world) {
  double best = -1.0;
  for (const Segment& s : world) {
    const double t = ray_hit(o, d, s);
    if (t > 0.0 && (best < 0.0 || t < best)) best = t;
  }
  return best;
}

// The four sides of an axis-aligned rectangle centred at c.
inline std::vector<Segment> box(Vec2 c, double length, double width) {
  const double hx = 0.5 * length, hy = 0.5 * width;
  const Vec2 p0{c.x - hx, c.y - hy}, p1{c.x + hx, c.y - hy}, p2{c.x + hx, c.y + hy}, p3{c.x - hx, c.y + hy};
  return {{p0, p1}, {p1, p2}, {p2, p3}, {p3, p0}};
}

inline void append(std::vector<Segment>& to, const std::vector<Segment>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// A PICO scan from robot pose `robot` (world frame) of `world`.
inline msgs::LaserScan make_scan(const std::vector<Segment>& world, const Pose2& robot, double noise_m, Noise& noise,
                                 int64_t stamp_ns, uint64_t seq = 1) {
  msgs::LaserScan scan;
  scan.header.stamp_ns = stamp_ns;
  scan.header.seq = seq;
  msgs::set_pico_geometry(scan);
  for (uint32_t i = 0; i < scan.count; ++i) {
    const double a = robot.theta + scan.angle_min + i * scan.angle_increment;
    const double t = cast_ray(position(robot), {std::cos(a), std::sin(a)}, world);
    double r = t > 0.0 ? t + noise.uniform(noise_m) : 0.0;
    if (r > robot::kLaserRangeMax) r = 0.0;
    scan.ranges[i] = static_cast<float>(r);
  }
  return scan;
}

}  // namespace pp::test
