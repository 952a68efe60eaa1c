// Ray casting, rooms, clearance and kinematics for the mission tests.
#include "mini_world.hpp"

#include <algorithm>
#include <cmath>

#include "core/robot.hpp"

namespace pp::mission::test {

Walls closed_room(double w, double h) {
  return {{{0, 0}, {w, 0}}, {{w, 0}, {w, h}}, {{w, h}, {0, h}}, {{0, h}, {0, 0}}};
}

Room make_room(double w, double h, Side side, double offset, double width, double length) {
  // Built for the east wall, then mapped onto the requested wall.
  const double wall_len = (side == Side::east || side == Side::west) ? h : w;
  const double depth = (side == Side::east || side == Side::west) ? w : h;
  // In a local frame: the exit wall is x = depth, running y in [0, wall_len].
  const double y0 = offset, y1 = offset + width;
  Walls local = {
      {{0, 0}, {depth, 0}},
      {{depth, 0}, {depth, y0}},
      {{depth, y1}, {depth, wall_len}},
      {{depth, wall_len}, {0, wall_len}},
      {{0, wall_len}, {0, 0}},
      {{depth, y0}, {depth + length, y0}},
      {{depth, y1}, {depth + length, y1}},
  };
  Room r;
  r.w = w;
  r.h = h;
  r.side = side;
  r.width = width;
  auto map = [&](Vec2 p) -> Vec2 {
    switch (side) {
      case Side::east:
        return p;
      case Side::west:
        return {w - p.x, p.y};
      case Side::north:
        return {p.y, p.x};
      case Side::south:
        return {p.y, h - p.x};
    }
    return p;
  };
  for (const Segment& s : local) r.walls.push_back({map(s.a), map(s.b)});
  const Vec2 mid = map({depth, 0.5 * (y0 + y1)});
  const Vec2 ahead = map({depth + 1.0, 0.5 * (y0 + y1)});
  r.entrance_mid = mid;
  r.direction = ahead - mid;
  r.finish = {map({depth + 3.0, y0}), map({depth + 3.0, y1})};
  return r;
}

msgs::LaserScan cast_scan(const Walls& walls, const Pose2& pose, double noise_m, uint64_t seed) {
  msgs::LaserScan scan;
  msgs::set_pico_geometry(scan);
  uint64_t state = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  for (uint32_t i = 0; i < scan.count; ++i) {
    const double a = pose.theta + scan.angle_min + i * scan.angle_increment;
    const Vec2 d{std::cos(a), std::sin(a)};
    const Vec2 o = position(pose);
    double best = 1e9;
    for (const Segment& s : walls) {
      const Vec2 e = s.b - s.a;
      const double den = cross(d, e);
      if (std::fabs(den) < 1e-12) continue;
      const double t = cross(s.a - o, e) / den;  // along the ray
      const double u = cross(s.a - o, d) / den;  // along the segment
      if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double unit = static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
    const double r = best + noise_m * (2.0 * unit - 1.0);
    scan.ranges[i] = best <= robot::kLaserRangeMax ? static_cast<float>(r) : 0.0f;  // no return: 0
  }
  return scan;
}

namespace {

double segment_distance(const Segment& p, const Segment& q) {
  // Intersecting segments are at distance 0.
  const Vec2 r = p.b - p.a, s = q.b - q.a;
  const double den = cross(r, s);
  if (std::fabs(den) > 1e-12) {
    const double t = cross(q.a - p.a, s) / den, u = cross(q.a - p.a, r) / den;
    if (t >= 0 && t <= 1 && u >= 0 && u <= 1) return 0.0;
  }
  return std::min({distance(p.a, q), distance(p.b, q), distance(q.a, p), distance(q.b, p)});
}

}  // namespace

double clearance(const Walls& walls, const Pose2& pose) {
  const Vec2 c[4] = {transform(pose, {robot::kFootprintXMin, robot::kFootprintYMin}),
                     transform(pose, {robot::kFootprintXMax, robot::kFootprintYMin}),
                     transform(pose, {robot::kFootprintXMax, robot::kFootprintYMax}),
                     transform(pose, {robot::kFootprintXMin, robot::kFootprintYMax})};
  double best = 1e9;
  for (const Segment& w : walls)
    for (int k = 0; k < 4; ++k) best = std::min(best, segment_distance({c[k], c[(k + 1) % 4]}, w));
  return best;
}

Pose2 integrate(const Pose2& pose, const Twist& t, double dt) {
  // Constant body twist: closed form (exact circular arc).
  const double dth = t.w * dt;
  Vec2 local;
  if (std::fabs(dth) < 1e-9) {
    local = {t.vx * dt, t.vy * dt};
  } else {
    const double s = std::sin(dth) / t.w, c = (1.0 - std::cos(dth)) / t.w;
    local = {s * t.vx - c * t.vy, c * t.vx + s * t.vy};
  }
  const Vec2 p = transform(pose, local);
  return {p.x, p.y, wrap_angle(pose.theta + dth)};
}

bool footprint_past(const Pose2& pose, const Segment& line, Vec2 inside) {
  const Vec2 d = line.b - line.a;
  const double side_inside = cross(d, inside - line.a);
  const Vec2 c[4] = {transform(pose, {robot::kFootprintXMin, robot::kFootprintYMin}),
                     transform(pose, {robot::kFootprintXMax, robot::kFootprintYMin}),
                     transform(pose, {robot::kFootprintXMax, robot::kFootprintYMax}),
                     transform(pose, {robot::kFootprintXMin, robot::kFootprintYMax})};
  for (const Vec2& p : c)
    if (cross(d, p - line.a) * side_inside >= 0.0) return false;
  return true;
}

}  // namespace pp::mission::test
