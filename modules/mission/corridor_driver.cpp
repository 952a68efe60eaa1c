// Centre-line tracking in the corridor frame with per-scan wall corrections, and the stop rule.
#include "mission/corridor_driver.hpp"

#include <algorithm>
#include <cmath>

#include "mission/corridor_fit.hpp"

namespace pp::mission {

void CorridorDriver::start(Vec2 entrance_mid, Vec2 direction, double width, double heading_offset) noexcept {
  origin_ = entrance_mid;
  const double l = norm(direction);
  dir_ = l > 1e-9 ? (1.0 / l) * direction : Vec2{1.0, 0.0};
  width_ = width;
  heading_offset_ = heading_offset;
  s_ = 0.0;
  t_ = 0.0;
  finished_ = false;
}

double CorridorDriver::heading_offset_for(double width, double corridor_heading,
                                          double robot_heading) const noexcept {
  if (width >= p_.sideways_below_width) return 0.0;
  // Sideways: whichever side needs the smaller turn from where the robot points now.
  return wrap_angle(robot_heading - corridor_heading) >= 0.0 ? kPi / 2 : -kPi / 2;
}

Pose2 CorridorDriver::axis() const noexcept {
  return {origin_.x, origin_.y, std::atan2(dir_.y, dir_.x)};
}

Twist CorridorDriver::step(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  if (finished_) return {};
  Pose2 ax = axis();
  Pose2 q = compose(inverse(ax), odom);  // robot in the corridor frame
  s_ = q.x;
  const double hw = 0.5 * width_;

  // Correct the believed centre line from the side walls seen now.
  {
    const Pose2 corridor_in_robot = compose(inverse(odom), ax);
    CorridorWindow w;
    w.half_width = hw;
    w.band = std::min(0.25, 0.6 * hw);
    w.s_min = std::max(0.10, s_ - 1.0);
    w.s_max = s_ + 1.5;
    w.s_ref = s_;
    const CorridorFit fit = fit_corridor(scan, corridor_in_robot, w);
    bool have = false;
    double c = 0.0, slope = 0.0;
    if (fit.left() && fit.right()) {
      c = 0.5 * (fit.left_offset + fit.right_offset);
      slope = 0.5 * (fit.left_slope + fit.right_slope);
      const double measured = fit.left_offset - fit.right_offset;
      if (measured > 0.3 && measured < 2.2) width_ = 0.8 * width_ + 0.2 * measured;
      have = true;
    } else if (fit.left()) {
      c = fit.left_offset - hw;
      slope = fit.left_slope;
      have = true;
    } else if (fit.right()) {
      c = fit.right_offset + hw;
      slope = fit.right_slope;
      have = true;
    }
    if (have && std::fabs(c) < 0.3 && std::fabs(slope) < 0.3) {
      const Vec2 at_robot = origin_ + s_ * dir_;
      const Vec2 new_dir = rotate(dir_, p_.correction_gain * std::atan(slope));
      const Vec2 left{-new_dir.y, new_dir.x};
      origin_ = at_robot + (p_.correction_gain * c) * left - s_ * new_dir;
      dir_ = new_dir;
      ax = axis();
      q = compose(inverse(ax), odom);
      s_ = q.x;
    }
  }
  t_ = q.y;

  const Pose2 corridor_in_robot = compose(inverse(odom), ax);
  const bool sideways = std::fabs(heading_offset_) > 0.1;
  const double half_len = sideways ? 0.20 : 0.10;    // footprint extent along the corridor
  const double half_across = sideways ? 0.10 : 0.20;
  // Nearest thing straight ahead in the robot's lane.
  double ahead = 1e9;
  {
    const Pose2 to_corridor = inverse(corridor_in_robot);
    for (uint32_t i = 0; i < scan.count; ++i) {
      const Vec2 p = transform(to_corridor, scan.items[i].p);
      if (p.x < s_ + half_len - 0.02 || std::fabs(p.y - t_) > half_across + 0.05) continue;
      ahead = std::min(ahead, p.x - s_ - half_len);
    }
  }
  if (s_ >= p_.stop_travel || (s_ >= p_.min_travel && ahead < p_.front_stop)) {
    finished_ = true;
    return {};
  }

  double v_s = p_.speed;
  if (s_ < 0.3) v_s *= std::clamp(1.0 - std::fabs(t_) / 0.15, 0.2, 1.0);  // line up before entering
  v_s *= std::clamp((ahead - p_.front_stop) / 0.4, 0.0, 1.0);
  const double v_t = std::clamp(-p_.lateral_gain * t_, -p_.max_lateral, p_.max_lateral);
  const double psi = wrap_angle(q.theta);
  const double herr = wrap_angle(heading_offset_ - psi);
  if (std::fabs(herr) > 0.3) v_s *= 0.3;  // mostly turn first (never happens once lined up)
  const Vec2 v = rotate(Vec2{v_s, v_t}, -psi);
  Twist out;
  out.vx = v.x;
  out.vy = v.y;
  out.w = std::clamp(p_.heading_gain * herr, -p_.max_turn, p_.max_turn);
  return out;
}

}  // namespace pp::mission
