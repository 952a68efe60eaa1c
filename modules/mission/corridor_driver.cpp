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
  travel_ = 0.0;
  fit_from_ = 0.10;
  bends_ = 0;
  turning_ = false;
  finished_ = false;
}

double CorridorDriver::heading_offset_for(double width, double corridor_heading, double robot_heading) const noexcept {
  if (width >= p_.sideways_below_width) return 0.0;
  // Sideways: whichever side needs the smaller turn from where the robot points now.
  return wrap_angle(robot_heading - corridor_heading) >= 0.0 ? kPi / 2 : -kPi / 2;
}

Pose2 CorridorDriver::axis() const noexcept { return {origin_.x, origin_.y, std::atan2(dir_.y, dir_.x)}; }

namespace {

constexpr int kMinFitPoints = 30;  // per side wall, for a correction of the centre line

// Nearest scan point ahead of the footprint in its lane (corridor frame `to_corridor`), measured
// from the footprint's front; 1e9 when the lane is clear. The side walls (|t| near hw) are not
// ahead, even while the robot is off the centre line (just after a bend).
double lane_ahead(const sensing::ScanPoints& scan, const Pose2& to_corridor, double s, double t, double half_len,
                  double half_across, double hw) noexcept {
  double ahead = 1e9;
  for (uint32_t i = 0; i < scan.count; ++i) {
    const Vec2 p = transform(to_corridor, scan.items[i].p);
    if (p.x < s + half_len - 0.02 || std::fabs(p.y - t) > half_across + 0.05 || std::fabs(p.y) > hw - 0.04) continue;
    ahead = std::min(ahead, p.x - s - half_len);
  }
  return ahead;
}

// The farthest point of either side wall seen from s - 0.5 on (corridor frame): where the walls end
// when the corridor opens ahead. -1e9 when neither side shows.
double walls_end(const sensing::ScanPoints& scan, const Pose2& to_corridor, double s, double hw) noexcept {
  double end = -1e9;
  for (uint32_t i = 0; i < scan.count; ++i) {
    const Vec2 p = transform(to_corridor, scan.items[i].p);
    if (p.x < s - 0.5 || std::fabs(std::fabs(p.y) - hw) > 0.15) continue;
    end = std::max(end, p.x);
  }
  return end;
}

}  // namespace

bool CorridorDriver::take_bend(const sensing::ScanPoints& scan, const Pose2& odom, double wall_s) noexcept {
  const double hw = 0.5 * width_;
  const Pose2 robot = compose(inverse(axis()), odom);  // the robot in the corridor frame
  // Beside the bend's square, one side is wall (its points at |t| = hw) and the other is the next
  // leg (nothing there). A side the laser cannot see (behind a sideways robot) gives no evidence.
  int count[2] = {0, 0};
  for (uint32_t i = 0; i < scan.count; ++i) {
    const Vec2 p = transform(robot, scan.items[i].p);
    if (p.x < wall_s - width_ + 0.1 || p.x > wall_s - 0.1) continue;
    if (p.y > hw - 0.1 && p.y < hw + 0.5) ++count[0];
    if (p.y < -hw + 0.1 && p.y > -hw - 0.5) ++count[1];
  }
  bool visible[2];
  for (int k = 0; k < 2; ++k) {
    const double side_angle = wrap_angle((k == 0 ? kPi / 2 : -kPi / 2) - robot.theta);
    visible[k] = std::fabs(side_angle) < 1.9;
  }
  int open = -1;
  const bool clear[2] = {count[0] <= 2, count[1] <= 2};
  const bool wall[2] = {count[0] >= 5, count[1] >= 5};
  if (visible[0] && visible[1]) {
    if (clear[0] && wall[1]) open = 0;
    if (clear[1] && wall[0]) open = 1;
  } else {
    for (int k = 0; k < 2; ++k) {
      if (!visible[k]) continue;
      if (clear[k])
        open = k;
      else if (wall[k])
        open = 1 - k;
    }
  }
  if (open < 0) return false;
  const double side = open == 0 ? 1.0 : -1.0;
  const double s_c = wall_s - hw;  // the next leg's centre line, across this one
  const Vec2 centre = origin_ + s_c * dir_;
  travel_ += s_c;
  origin_ = centre;
  dir_ = rotate(dir_, side * kPi / 2);
  // The same heading: a head-on leg goes on sideways and a sideways one head-on; only where that
  // would mean backing into the unseen does the robot turn, a quarter, standing in the bend's
  // square (the only place a narrow corridor leaves room to turn).
  heading_offset_ = wrap_angle(heading_offset_ - side * kPi / 2);
  turning_ = std::fabs(heading_offset_) > kPi / 2 + 0.1;
  if (turning_) heading_offset_ = wrap_angle(heading_offset_ - (heading_offset_ > 0.0 ? kPi / 2 : -kPi / 2));
  fit_from_ = hw + 0.15;
  ++bends_;
  return true;
}

// Corrects the believed centre line (origin_, dir_) and width from the side walls seen now,
// fitted up to a corridor width short of wall_s (a wall across the way: a bend).
void CorridorDriver::correct_centre_line(const sensing::ScanPoints& scan, const Pose2& odom, double wall_s) noexcept {
  const double hw = 0.5 * width_;
  const Pose2 ax = axis();
  const Pose2 corridor_in_robot = compose(inverse(odom), ax);
  CorridorWindow w;
  w.half_width = hw;
  w.band = std::min(0.25, 0.6 * hw);
  w.s_min = std::max(fit_from_, s_ - 1.0);
  w.s_max = std::min(s_ + 1.5, wall_s - width_ - 0.1);
  w.s_ref = s_;
  const CorridorFit fit = w.s_max > w.s_min ? fit_corridor(scan, corridor_in_robot, w) : CorridorFit{};
  bool have = false;
  double c = 0.0, slope = 0.0;
  // Both walls: their middle and the width, unless the two disagree with the width believed (one
  // of them caught something else, e.g. a wall across the way seen through the bend).
  const double measured = fit.left_offset - fit.right_offset;
  // Near a bend the walls are seen only behind the robot, at the laser's edge: a fit of few points
  // is no evidence.
  const bool left = fit.left_points >= kMinFitPoints, right = fit.right_points >= kMinFitPoints;
  if (left && right && std::fabs(measured - width_) < 0.2) {
    c = 0.5 * (fit.left_offset + fit.right_offset);
    slope = 0.5 * (fit.left_slope + fit.right_slope);
    width_ = 0.8 * width_ + 0.2 * measured;
    have = true;
  } else if (left && right) {
    have = false;
  } else if (left) {
    c = fit.left_offset - hw;
    slope = fit.left_slope;
    have = true;
  } else if (right) {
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
  }
}

// The request in the robot frame: along the centre line at speed (slower to line up, before
// something ahead and while far off the heading), back to it across, the quarter turn at a bend.
Twist CorridorDriver::command(double psi, double ahead) noexcept {
  double v_s = p_.speed;
  if (s_ < 0.3) v_s *= std::clamp(1.0 - std::fabs(t_) / 0.15, 0.2, 1.0);  // line up before entering
  v_s *= std::clamp((ahead - p_.front_stop) / 0.4, 0.0, 1.0);
  const double v_t = std::clamp(-p_.lateral_gain * t_, -p_.max_lateral, p_.max_lateral);
  const double herr = wrap_angle(heading_offset_ - psi);
  if (turning_) {
    // The quarter turn at a bend: to the square's middle first, then turn there, then go on.
    const bool centred = std::fabs(s_) < 0.04 && std::fabs(t_) < 0.04;
    if (std::fabs(herr) < 0.05) turning_ = false;
    const Vec2 v = rotate(Vec2{std::clamp(-p_.lateral_gain * s_, -p_.max_lateral, p_.max_lateral), v_t}, -psi);
    return {v.x, v.y, centred ? std::clamp(p_.heading_gain * herr, -p_.max_turn, p_.max_turn) : 0.0};
  }
  if (std::fabs(herr) > 0.3) v_s *= 0.3;  // mostly turn first (never happens once lined up)
  const Vec2 v = rotate(Vec2{v_s, v_t}, -psi);
  Twist out;
  out.vx = v.x;
  out.vy = v.y;
  out.w = std::clamp(p_.heading_gain * herr, -p_.max_turn, p_.max_turn);
  return out;
}

Twist CorridorDriver::step(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  if (finished_) return {};
  const bool sideways0 = std::fabs(heading_offset_) > 0.1;
  Pose2 ax = axis();
  Pose2 q = compose(inverse(ax), odom);  // robot in the corridor frame
  s_ = q.x;
  double hw = 0.5 * width_;
  // A wall across the way ahead is a bend: its square and the next leg's walls are no side walls,
  // so the side-wall fit stops a corridor width short of it.
  double wall_s = 1e9;
  {
    const double ahead0 = lane_ahead(scan, q, s_, q.y, sideways0 ? 0.20 : 0.10, sideways0 ? 0.10 : 0.20, hw);
    if (ahead0 < 1e8) wall_s = s_ + (sideways0 ? 0.20 : 0.10) + ahead0;
  }

  // Correct the believed centre line from the side walls seen now.
  correct_centre_line(scan, odom, wall_s);
  ax = axis();
  q = compose(inverse(ax), odom);
  s_ = q.x;
  hw = 0.5 * width_;
  t_ = q.y;

  bool sideways = std::fabs(heading_offset_) > 0.1;
  double half_len = sideways ? 0.20 : 0.10;  // footprint extent along the corridor
  double half_across = sideways ? 0.10 : 0.20;
  // Nearest thing straight ahead in the robot's lane.
  double ahead = lane_ahead(scan, q, s_, t_, half_len, half_across, hw);
  // At a bend: once in its square (or as far in as the front stop lets it), the next leg; never
  // before the robot is past the last bend's corner (its walls are still close round it there).
  if (ahead < 1e8 && s_ > fit_from_) {
    const double wall = s_ + half_len + ahead;
    if ((s_ >= wall - hw - 0.03 || ahead <= p_.front_stop + 0.08) && take_bend(scan, odom, wall)) {
      ax = axis();
      q = compose(inverse(ax), odom);
      s_ = q.x;
      t_ = q.y;
      sideways = std::fabs(heading_offset_) > 0.1;
      half_len = sideways ? 0.20 : 0.10;
      half_across = sideways ? 0.10 : 0.20;
      ahead = lane_ahead(scan, q, s_, t_, half_len, half_across, hw);
    }
  }
  const double travel = travel_ + s_;
  // The end: stop_travel into this leg, something close ahead once far enough in, or the open end
  // (nothing ahead, the side walls end at the footprint's front).
  const bool open_end = ahead > 1.5 && s_ + half_len >= walls_end(scan, q, s_, hw) - 0.05;
  if (s_ >= p_.stop_travel || (travel >= p_.min_travel && (ahead < p_.front_stop || open_end))) {
    finished_ = true;
    return {};
  }

  return command(wrap_angle(q.theta), ahead);
}

}  // namespace pp::mission
