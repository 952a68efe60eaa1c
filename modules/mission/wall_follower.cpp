// The bounded six-phase wall follower (see wall_follower.hpp).
#include "mission/wall_follower.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mission/corridor_fit.hpp"

namespace pp::mission {

const char* to_string(WallFollowPhase p) noexcept {
  switch (p) {
    case WallFollowPhase::find_wall:
      return "1 find wall";
    case WallFollowPhase::align_wall:
      return "2 align with the wall";
    case WallFollowPhase::follow_wall:
      return "3 follow the wall";
    case WallFollowPhase::turn_corner:
      return "3 turn at the corner";
    case WallFollowPhase::pass_exit:
      return "4 pass the opening";
    case WallFollowPhase::centre_exit:
      return "4 centre on the opening";
    case WallFollowPhase::align_exit:
      return "4 align with the exit";
    case WallFollowPhase::corridor:
      return "5 drive the corridor";
    case WallFollowPhase::done:
      return "6 stopped past the corridor";
    case WallFollowPhase::gave_up:
      return "no exit found";
  }
  return "?";
}

namespace {

// Smallest valid range among beams within half_width of `centre` (rad); 1e9 when all are free.
double min_range_in(const sensing::ScanPoints& scan, double centre, double half_width) noexcept {
  double m = 1e9;
  for (uint32_t i = 0; i < scan.count; ++i) {
    const sensing::ScanPoint& sp = scan.items[i];
    if (std::fabs(wrap_angle(sp.angle - centre)) > half_width) continue;
    m = std::min(m, sp.range);
  }
  return m;
}

// The wall beside the robot on its right: the nearest extracted line running roughly along the
// robot's x axis that spans the robot's side. Lines seen through an opening (the corridor's side
// walls) run across and are ignored. distance > 0, angle = the wall's direction in the robot frame.
bool right_wall(const sensing::Lines& lines, double& distance, double& angle) noexcept {
  bool found = false;
  for (uint32_t i = 0; i < lines.count; ++i) {
    const sensing::Line& l = lines.items[i];
    Vec2 d = l.b - l.a;
    if (d.x < 0.0) d = -1.0 * d;
    const double a = std::atan2(d.y, d.x);
    if (std::fabs(a) > 0.6) continue;
    if (std::max(l.a.x, l.b.x) < -0.1 || std::min(l.a.x, l.b.x) > 0.2) continue;
    // Offset of the line at x = 0 (negative: on the right).
    const double y0 = l.a.y + (0.0 - l.a.x) * (d.x > 1e-9 ? d.y / d.x : 0.0);
    if (y0 > -0.05 || y0 < -1.5) continue;
    const double dist = -y0 * std::cos(a);
    if (!found || dist < distance) {
      distance = dist;
      angle = a;
      found = true;
    }
  }
  return found;
}

}  // namespace

bool narrow_cone_free(const sensing::ScanPoints& scan, int beams, double increment, double free_range) noexcept {
  if (scan.beams == 0) return false;
  const double half = 0.5 * beams * increment;
  for (uint32_t i = 0; i < scan.count; ++i) {
    const sensing::ScanPoint& sp = scan.items[i];
    if (std::fabs(sp.angle) <= half && sp.range < free_range) return false;
  }
  return true;
}

void WallFollower::start(const Pose2& odom, double now_s) noexcept {
  follow_since_ = now_s;
  max_rotation_ = 0.0;
  enter(WallFollowPhase::find_wall, odom, now_s);
}

void WallFollower::enter(WallFollowPhase p, const Pose2& odom, double now_s) noexcept {
  phase_ = p;
  phase_since_ = now_s;
  phase_pose_ = odom;
  rotated_ = 0.0;
  last_theta_ = odom.theta;
  free_seen_ = false;
  blocked_seen_ = false;
  facing_middle_ = false;
}

bool WallFollower::enter_corridor_if_in_one(const sensing::ScanPoints& scan, const Pose2& odom, double right,
                                            double angle, double now_s, int64_t now_ns, uint64_t& seq,
                                            EventList& events) noexcept {
  // Walls close on both sides, the way ahead open, and both walls going on ahead (looking back into
  // the room from inside the corridor they end): this is the corridor. A corridor flush with the
  // room's corner continues the followed wall, and driving straight may enter one head-on.
  if (right < 0.0) right = min_range_in(scan, -kPi / 2, p_.side_half_cone);
  const double left = min_range_in(scan, kPi / 2, p_.side_half_cone);
  const double width = right + left;
  if (left >= p_.corridor_max_width || width >= p_.corridor_max_width ||
      min_range_in(scan, 0.0, p_.front_half_cone) <= p_.exit_free_range)
    return false;
  CorridorWindow w;
  w.half_width = 0.5 * width;
  w.band = 0.15;
  w.s_min = 0.8;
  w.s_max = 2.0;
  w.s_ref = 0.0;
  const CorridorFit ahead = fit_corridor(scan, Pose2{0.0, 0.5 * (left - right), angle}, w);
  if (!ahead.left() || !ahead.right()) return false;
  const Vec2 h{std::cos(odom.theta), std::sin(odom.theta)};
  const Vec2 left_dir{-h.y, h.x};
  driver_.start(position(odom) + (0.5 * (left - right)) * left_dir, h, width,
                driver_.heading_offset_for(width, odom.theta, odom.theta));
  enter(WallFollowPhase::corridor, odom, now_s);
  events.add(msgs::MissionEventKind::state, -1, now_ns, ++seq,
             "[escape] wall-follow phase %s: walls on both sides (%.2f m apart): in the corridor",
             to_string(WallFollowPhase::corridor), width);
  return true;
}

void WallFollower::say(Step& c, WallFollowPhase next, const char* why) noexcept {
  enter(next, c.odom, c.now_s);
  c.events.add(msgs::MissionEventKind::state, -1, c.now_ns, ++c.seq, "[escape] wall-follow phase %s: %s",
               to_string(next), why);
}

Twist WallFollower::step(const sensing::ScanPoints& scan, const Pose2& odom, double now_s, int64_t now_ns,
                         uint64_t& seq, EventList& events) noexcept {
  rotated_ += std::fabs(wrap_angle(odom.theta - last_theta_));
  last_theta_ = odom.theta;
  Step c{scan, odom, now_s, now_ns, seq, events, now_s - phase_since_};
  if (phase_ == WallFollowPhase::align_wall || phase_ == WallFollowPhase::turn_corner ||
      phase_ == WallFollowPhase::align_exit)
    max_rotation_ = std::max(max_rotation_, rotated_);
  if (phase_ != WallFollowPhase::corridor && phase_ != WallFollowPhase::done && phase_ != WallFollowPhase::gave_up &&
      now_s - follow_since_ > p_.follow_timeout_s) {
    say(c, WallFollowPhase::gave_up, "no exit found in time, falling back");
    return {};
  }
  switch (phase_) {
    case WallFollowPhase::find_wall:
      return find_wall(c);
    case WallFollowPhase::align_wall:
      return align_wall(c);
    case WallFollowPhase::follow_wall:
      return follow_wall(c);
    case WallFollowPhase::turn_corner:
      return turn_corner(c);
    case WallFollowPhase::pass_exit:
      return pass_exit(c);
    case WallFollowPhase::centre_exit:
      return centre_exit(c);
    case WallFollowPhase::align_exit:
      return align_exit(c);
    case WallFollowPhase::corridor:
      return corridor(c);
    case WallFollowPhase::done:
    case WallFollowPhase::gave_up:
      return {};
  }
  return {};
}

// Straight ahead until a wall is near (or the robot finds itself in the corridor).
Twist WallFollower::find_wall(Step& c) noexcept {
  Twist cmd;
  // Driving straight may take the robot into the corridor itself.
  if (enter_corridor_if_in_one(c.scan, c.odom, -1.0, 0.0, c.now_s, c.now_ns, c.seq, c.events)) return {};
  if (min_range_in(c.scan, 0.0, p_.front_half_cone) < p_.detect_distance) {
    say(c, WallFollowPhase::align_wall, "wall ahead, turning to put it on the right");
    return {};
  }
  if (c.in_phase > p_.find_wall_timeout_s) {
    say(c, WallFollowPhase::align_wall, "no wall ahead in time, aligning with the nearest one");
    return {};
  }
  cmd.vx = p_.speed;
  return cmd;
}

// Turns until the nearest return is on the right, at most half a turn and a bit.
Twist WallFollower::align_wall(Step& c) noexcept {
  Twist cmd;
  double best = 1e9, bearing = 0.0;
  for (uint32_t i = 0; i < c.scan.count; ++i)
    if (c.scan.items[i].range < best) {
      best = c.scan.items[i].range;
      bearing = c.scan.items[i].angle;
    }
  const double err = wrap_angle(bearing + kPi / 2);
  if (std::fabs(err) < 0.05) {
    say(c, WallFollowPhase::follow_wall, "parallel to the wall, following it");
    return {};
  }
  if (rotated_ > kPi + 0.3 || c.in_phase > p_.max_turn_s) {
    say(c, WallFollowPhase::follow_wall, "rotation bound reached, following anyway");
    return {};
  }
  cmd.w = std::clamp(1.5 * err, -p_.turn_rate, p_.turn_rate);
  return cmd;
}

// Along the right wall at wall_distance, until a wall ahead, an opening or the corridor.
Twist WallFollower::follow_wall(Step& c) noexcept {
  Twist cmd;
  if (min_range_in(c.scan, 0.0, p_.front_half_cone) < p_.detect_distance) {
    say(c, WallFollowPhase::turn_corner, "wall ahead: corner");
    return {};
  }
  extractor_.extract(c.scan, lines_);
  double dist = 0.0, angle = 0.0;
  const bool wall = right_wall(lines_, dist, angle);
  if (wall) last_wall_distance_ = dist;
  if (c.in_phase > 0.5 &&
      enter_corridor_if_in_one(c.scan, c.odom, wall ? dist : -1.0, angle, c.now_s, c.now_ns, c.seq, c.events))
    return {};
  if (c.in_phase > 0.5 && min_range_in(c.scan, -kPi / 2, p_.side_half_cone) > p_.wall_distance + p_.exit_free_extra) {
    hold_heading_ = c.odom.theta;
    say(c, WallFollowPhase::pass_exit, "no wall on the right: an opening");
    return {};
  }
  cmd.vx = p_.speed;
  if (wall) {
    cmd.vy = std::clamp(-1.0 * (dist - p_.wall_distance), -0.15, 0.15);
    cmd.w = std::clamp(1.5 * angle, -p_.turn_rate, p_.turn_rate);
  }
  return cmd;
}

// Left round an inside corner, a quarter turn within its bounds.
Twist WallFollower::turn_corner(Step& c) noexcept {
  Twist cmd;
  if (rotated_ >= kPi / 2 - 0.1 && min_range_in(c.scan, 0.0, p_.front_half_cone) > p_.detect_distance + 0.1) {
    say(c, WallFollowPhase::follow_wall, "turned the corner, following the new wall");
    return {};
  }
  if (rotated_ > kPi / 2 + 0.6 || c.in_phase > p_.max_turn_s) {
    say(c, WallFollowPhase::follow_wall, "rotation bound reached, following anyway");
    return {};
  }
  cmd.w = p_.turn_rate;
  return cmd;
}

// Straight past an opening on the right, measuring its width.
Twist WallFollower::pass_exit(Step& c) noexcept {
  Twist cmd;
  const double travel =
      dot(position(c.odom) - position(phase_pose_), Vec2{std::cos(hold_heading_), std::sin(hold_heading_)});
  const bool wall_again = min_range_in(c.scan, -kPi / 2, p_.side_half_cone) < p_.wall_distance + 0.5;
  const bool blocked = min_range_in(c.scan, 0.0, p_.front_half_cone) < p_.detect_distance;
  if (wall_again || blocked) {
    pass_travel_ = travel;
    exit_width_ = travel + 2.0 * p_.wall_distance * std::tan(p_.side_half_cone);
    char why[96];
    std::snprintf(why, sizeof(why), "opening about %.2f m wide, backing up to its middle", exit_width_);
    say(c, WallFollowPhase::centre_exit, why);
    return {};
  }
  if (travel > p_.max_pass_distance || c.in_phase > 20.0) {
    say(c, WallFollowPhase::follow_wall, "opening too wide for the exit, following on");
    return {};
  }
  cmd.vx = 0.15;
  cmd.w = std::clamp(1.5 * wrap_angle(hold_heading_ - c.odom.theta), -p_.turn_rate, p_.turn_rate);
  return cmd;
}

// Back to the opening's middle.
Twist WallFollower::centre_exit(Step& c) noexcept {
  Twist cmd;
  const double back =
      -dot(position(c.odom) - position(phase_pose_), Vec2{std::cos(hold_heading_), std::sin(hold_heading_)});
  if (back >= 0.5 * pass_travel_ || c.in_phase > 15.0) {
    say(c, WallFollowPhase::align_exit, "turning right into the exit (narrow cone, bounded)");
    return {};
  }
  cmd.vx = -0.15;
  cmd.w = std::clamp(1.5 * wrap_angle(hold_heading_ - c.odom.theta), -p_.turn_rate, p_.turn_rate);
  return cmd;
}

// Right into the opening: its free cone after the wall beside it, then its middle.
Twist WallFollower::align_exit(Step& c) noexcept {
  Twist cmd;
  if (facing_middle_) {
    const double err = wrap_angle(middle_heading_ - c.odom.theta);
    if (std::fabs(err) < 0.03 || c.in_phase > p_.max_turn_s) {
      const Vec2 h{std::cos(c.odom.theta), std::sin(c.odom.theta)};
      driver_.start(position(c.odom) + last_wall_distance_ * h, h, exit_width_,
                    driver_.heading_offset_for(exit_width_, c.odom.theta, c.odom.theta));
      say(c, WallFollowPhase::corridor, "facing the exit, driving the corridor's centre line");
      return {};
    }
    cmd.w = std::clamp(1.5 * err, -p_.turn_rate, p_.turn_rate);
    return cmd;
  }
  // Turning right from along the wall, the cone first looks down the room (free), then at the
  // wall beside the exit (blocked), then into the exit (free): only a free interval after a
  // blocked one is the exit.
  const bool free = narrow_cone_free(c.scan, p_.exit_cone_beams, p_.beam_increment, p_.exit_free_range);
  if (!free) blocked_seen_ = true;
  if (free && blocked_seen_) {
    if (!free_seen_) free_from_ = rotated_;
    free_seen_ = true;
    free_to_ = rotated_;
  }
  const bool bound = rotated_ > kPi / 2 + 0.8 || c.in_phase > p_.max_turn_s;
  if (free_seen_ && (!free || bound)) {
    // Face the middle of the free interval (turning right: headings decrease).
    middle_heading_ = wrap_angle(phase_pose_.theta - 0.5 * (free_from_ + free_to_));
    facing_middle_ = true;
    phase_since_ = c.now_s;
    return {};
  }
  if (bound) {
    say(c, WallFollowPhase::align_wall, "no free cone within the rotation bound, back to the wall");
    return {};
  }
  cmd.w = -0.5 * p_.turn_rate;
  return cmd;
}

// The corridor driver, until it has driven far enough in.
Twist WallFollower::corridor(Step& c) noexcept {
  const Twist cmd = driver_.step(c.scan, c.odom);
  if (driver_.finished()) {
    char why[96];
    std::snprintf(why, sizeof(why), "%.2f m into the corridor", driver_.progress());
    say(c, WallFollowPhase::done, why);
    return {};
  }
  return cmd;
}

}  // namespace pp::mission
