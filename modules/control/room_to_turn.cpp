// A turn in place, or the step away from what blocks it.
#include "control/room_to_turn.hpp"

#include <algorithm>
#include <cmath>

namespace pp::control {

Twist room_to_turn(const Twist& turn, const ClearMotion& clear, const RoomToTurnConfig& config) noexcept {
  if (std::hypot(turn.vx, turn.vy) > 0.01 || std::fabs(turn.w) < 0.05) return turn;
  const double dir = turn.w > 0.0 ? 1.0 : -1.0;
  if (clear.rotation_clear(dir, config.look)) return turn;
  if (clear.rotation_clear(-dir, config.look)) return {0.0, 0.0, -turn.w};
  Vec2 p;
  if (!clear.nearest_point(false, &p)) return turn;
  // Away from it along the outline's normal there: a wall along the rear edge sends the robot
  // straight ahead, not off along the bearing of the wall's nearest point.
  const Footprint& f = clear.footprint;
  Vec2 out = Vec2{std::clamp(p.x, f.x_min, f.x_max), std::clamp(p.y, f.y_min, f.y_max)} - p;
  if (norm(out) < 1e-9) out = -1.0 * p;  // inside the outline: away from the centre
  if (norm(out) < 1e-9) return turn;
  const Vec2 away = (1.0 / norm(out)) * out;
  // The directions in view, every 22.5 degrees, and the edges of the view (facing a wall, the way
  // away is nearly behind: the edge is the most of it the laser sees).
  double best = 1e-3;
  Twist step = turn;
  for (int k = -9; k <= 9; ++k) {
    const double ang = k == -9 ? -config.blind_angle : k == 9 ? config.blind_angle : k * kPi / 8.0;
    if (std::fabs(ang) > config.blind_angle) continue;
    const Vec2 d{std::cos(ang), std::sin(ang)};
    const double along = dot(d, away);
    if (along <= best || !clear.straight_clear(d, config.step_check)) continue;
    best = along;
    step = {config.step_speed * d.x, config.step_speed * d.y, 0.0};
  }
  // Nothing in view: facing a wall with both sides blocked (a box, a person), only straight back
  // makes room (when the way away is within 45 degrees of it). The laser cannot vouch for it: the
  // safety monitor lets it go only into space it has seen, and the points behind (the map's walls,
  // the memory, with a trusted pose) are checked here.
  const Vec2 back{-1.0, 0.0};
  if (best <= 1e-3 && dot(back, away) > 0.7 && clear.straight_clear(back, config.step_check)) {
    step = {-config.step_speed, 0.0, 0.0};
  }
  return step;
}

}  // namespace pp::control
