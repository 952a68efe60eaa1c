// Velocity scaling against scan points near the footprint (translation and the corners' sweep).
#include "mission/clearance_guard.hpp"

#include <algorithm>
#include <cmath>

#include "core/robot.hpp"

namespace pp::mission {

double footprint_distance(Vec2 p, Vec2* closest) noexcept {
  const Vec2 c{std::clamp(p.x, robot::kFootprintXMin, robot::kFootprintXMax),
               std::clamp(p.y, robot::kFootprintYMin, robot::kFootprintYMax)};
  if (closest) *closest = c;
  return norm(p - c);
}

Twist guard_clearance(const sensing::ScanPoints& scan, Twist cmd, const ClearanceParams& params,
                      double* min_clearance) noexcept {
  double nearest = 1e9;
  double nearest_push = params.stop_distance;
  Vec2 push_dir{};
  const double reach = robot::kHalfDiagonal + params.slow_distance;
  // The band the footprint sweeps when it translates: a point beside it (a corridor's side wall
  // while driving along it) cannot be reached by this translation and does not slow it.
  const double speed = std::hypot(cmd.vx, cmd.vy);
  const Vec2 across = speed > 1e-9 ? Vec2{-cmd.vy / speed, cmd.vx / speed} : Vec2{};
  const double half_band = 0.5 * (robot::kFootprintXMax - robot::kFootprintXMin) * std::fabs(across.x) +
                           0.5 * (robot::kFootprintYMax - robot::kFootprintYMin) * std::fabs(across.y);
  for (uint32_t i = 0; i < scan.count; ++i) {
    const sensing::ScanPoint& sp = scan.items[i];
    if (sp.range > reach) continue;
    Vec2 c;
    const double d = footprint_distance(sp.p, &c);
    nearest = std::min(nearest, d);
    if (d >= params.slow_distance) continue;
    const Vec2 u = d > 1e-6 ? (1.0 / d) * (sp.p - c) : Vec2{1.0, 0.0};
    const double allow =
        std::clamp((d - params.stop_distance) / (params.slow_distance - params.stop_distance), 0.0, 1.0);
    // Translation toward the point, if the point is in the swept band.
    const double toward = cmd.vx * u.x + cmd.vy * u.y;
    const bool in_band = speed <= 1e-9 || std::fabs(dot(sp.p, across)) <= half_band + params.stop_distance;
    if (toward > 0.0 && in_band) {
      const double cut = toward * (1.0 - allow);
      cmd.vx -= cut * u.x;
      cmd.vy -= cut * u.y;
    }
    if (d < nearest_push) {
      nearest_push = d;
      push_dir = u;
    }
    // Rotation: the closest footprint point moves with w x c.
    const double sweep = cmd.w * (-c.y * u.x + c.x * u.y);
    if (sweep > 0.0) cmd.w *= allow;
  }
  // One gentle push away from the nearest point that is already too close.
  if (nearest_push < params.stop_distance) {
    cmd.vx -= params.push_speed * push_dir.x;
    cmd.vy -= params.push_speed * push_dir.y;
  }
  if (min_clearance) *min_clearance = nearest;
  return cmd;
}

}  // namespace pp::mission
