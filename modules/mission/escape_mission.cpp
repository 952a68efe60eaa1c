// The escape mission's phases (see escape_mission.hpp).
#include "mission/escape_mission.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>

#include "mission/corridor_fit.hpp"

namespace pp::mission {

using msgs::MissionEventKind;

namespace {

// The room-middle estimate's points: one in kCloudStride scan points, so that the ring holds a whole
// look round (about 8 s at 50 Hz) and the middle is the room's, not the last wall's.
constexpr std::size_t kCloudCapacity = 4096;
constexpr uint32_t kCloudStride = 100;

// Behind the robot the laser is blind, and the safety monitor lets it back up only into space it has
// seen (it refuses translation more than 0.1 rad behind sideways): a target farther round than this is
// turned to first, so the robot looks where it is about to go.
constexpr double kLookFirstBearing = 1.6;  // rad

// The turn that looks at a target at robot-frame offset e, or nothing when it is in view already.
bool look_first(Vec2 e, double max_turn, Twist& turn) noexcept {
  const double bearing = std::atan2(e.y, e.x);
  if (std::fabs(bearing) <= kLookFirstBearing) return false;
  turn = {0.0, 0.0, std::clamp(1.5 * bearing, -max_turn, max_turn)};
  return true;
}

// The mission takes whatever scan geometry arrives and never flags a still robot's scan as frozen.
sensing::ScanParams scan_params() noexcept {
  sensing::ScanParams p;
  p.frozen_repeats = 0;
  return p;
}

double percentile(std::vector<double>& v, std::size_t n, double q) noexcept {
  const std::size_t k = std::min(n - 1, static_cast<std::size_t>(q * static_cast<double>(n - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.begin() + static_cast<std::ptrdiff_t>(n));
  return v[k];
}

}  // namespace

Result<EscapeStrategy> parse_escape_strategy(const std::string& name) {
  if (name == "gap" || name == "default") return EscapeStrategy::gap;
  if (name == "wall-follow" || name == "wall_follow") return EscapeStrategy::wall_follow;
  return Error{"--strategy: unknown value '" + name + "' (allowed: gap, wall-follow)"};
}

const char* to_string(EscapeStrategy s) noexcept { return s == EscapeStrategy::gap ? "gap" : "wall-follow"; }

const char* to_string(EscapePhase p) noexcept {
  switch (p) {
    case EscapePhase::waiting_for_scan:
      return "waiting_for_scan";
    case EscapePhase::searching:
      return "searching";
    case EscapePhase::relocating:
      return "relocating";
    case EscapePhase::approaching:
      return "approaching";
    case EscapePhase::corridor:
      return "corridor";
    case EscapePhase::wall_follow:
      return "wall_follow";
    case EscapePhase::done:
      return "done";
  }
  return "?";
}

EscapeMission::EscapeMission(const EscapeConfig& config)
    : cfg_(config),
      detector_(config.gap),
      memory_(config.openings),
      free_direction_(config.free_direction),
      driver_(config.corridor),
      wall_follower_(config.wall_follow, config.corridor),
      interpreter_(scan_params()),
      cloud_(kCloudCapacity),
      scratch_(kCloudCapacity) {}

void EscapeMission::emit(MissionEventKind kind, const char* fmt, ...) noexcept {
  va_list args;
  va_start(args, fmt);
  out_.events.add_v(kind, -1, now_ns_, ++event_seq_, fmt, args);
  va_end(args);
}

void EscapeMission::enter(EscapePhase p) noexcept {
  phase_ = p;
  phase_since_ = now_;
}

const EscapeOutput& EscapeMission::step(int64_t now_ns, const msgs::LaserScan& scan,
                                        const msgs::Odometry& odom) noexcept {
  interpreter_.interpret(scan, points_);  // the mission judges only the points, not the flags
  return step(now_ns, points_, Pose2{odom.x, odom.y, odom.theta});
}

const EscapeOutput& EscapeMission::step(int64_t now_ns, const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  now_ns_ = now_ns;
  now_ = static_cast<double>(now_ns) * 1e-9;
  out_.events.clear();
  if (!started_) {
    started_ = true;
    start_time_ = now_;
    phase_since_ = now_;
    still_ref_ = odom;
    still_since_ = now_;
    emit(MissionEventKind::state, "[escape] strategy %s: finding the exit from the laser alone",
         to_string(cfg_.strategy));
  }
  // A scan without a single return is open space (past the corridor's end), not a missing scan;
  // only a scan with no beams at all means there is nothing to go on.
  const bool have_scan = scan.beams > 0;

  Twist cmd;
  if (phase_ == EscapePhase::done) {
    cmd = {};
  } else if (!have_scan) {
    if (no_scan_since_ < 0.0 || now_ - last_no_scan_report_ >= 10.0) {
      if (no_scan_since_ < 0.0) no_scan_since_ = now_;
      last_no_scan_report_ = now_;
      emit(MissionEventKind::state, "[escape] no laser data for %.0f s: holding still", now_ - no_scan_since_);
    }
    cmd = {};  // without a scan nothing may move
  } else {
    no_scan_since_ = -1.0;
    if (phase_ == EscapePhase::waiting_for_scan) {
      if (cfg_.strategy == EscapeStrategy::gap) {
        start_search(odom);
      } else {
        wall_follower_.start(odom, now_);
        enter(EscapePhase::wall_follow);
        emit(MissionEventKind::state, "[escape] wall-follow phase %s: straight ahead until a wall",
             to_string(WallFollowPhase::find_wall));
      }
    }
    cmd = step_phase(scan, odom);
    if (phase_ != EscapePhase::done) {
      cmd = idle_guard(cmd, odom);
      cmd = guard_clearance(scan, cmd, cfg_.clearance);
    }
  }
  cmd = clip(cmd, cfg_.max_speed, cfg_.max_turn);
  out_.twist = cmd;
  out_.command = msgs::BaseCommand{};
  out_.command.header.stamp_ns = now_ns_;
  out_.command.vx = cmd.vx;
  out_.command.vy = cmd.vy;
  out_.command.w = cmd.w;
  out_.command.source = msgs::CommandSource::mission;
  out_.status = phase_ == EscapePhase::done ? MissionStatus::success : MissionStatus::running;
  return out_;
}

void EscapeMission::start_search(const Pose2& odom) noexcept {
  enter(EscapePhase::searching);
  rotated_ = 0.0;
  last_theta_ = odom.theta;
  emit(MissionEventKind::state,
       "[escape] searching: looking for a gap in the wall, turning in place "
       "(at most %.0f deg)",
       cfg_.search_angle * 180.0 / kPi);
}

void EscapeMission::start_relocate(const Pose2& odom) noexcept {
  search_dir_ = -search_dir_;
  Vec2 target = position(odom);
  if (cloud_size_ >= 50) {
    const std::size_t n = cloud_size_;
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = cloud_[i].x;
    const double lo_x = percentile(scratch_, n, 0.05), hi_x = percentile(scratch_, n, 0.95);
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = cloud_[i].y;
    const double lo_y = percentile(scratch_, n, 0.05), hi_y = percentile(scratch_, n, 0.95);
    const Vec2 centre{0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y)};
    const double ex = hi_x - lo_x, ey = hi_y - lo_y;
    // Look again from the middle first, then from the middles of the room's quarters, crosswise
    // (a box may hide the exit from one side of the room, never from all).
    const Vec2 offsets[5] = {
        {0, 0}, {0.25 * ex, 0.25 * ey}, {-0.25 * ex, -0.25 * ey}, {0.25 * ex, -0.25 * ey}, {-0.25 * ex, 0.25 * ey}};
    target = centre + offsets[relocations_ % 5];
    const double m = 0.45;
    target.x = (lo_x + m < hi_x - m) ? std::clamp(target.x, lo_x + m, hi_x - m) : centre.x;
    target.y = (lo_y + m < hi_y - m) ? std::clamp(target.y, lo_y + m, hi_y - m) : centre.y;
  }
  ++relocations_;
  relocate_target_ = target;
  enter(EscapePhase::relocating);
  emit(MissionEventKind::state,
       "[escape] relocating: no exit seen in a full turn, moving to (%.2f, %.2f) near the room's middle "
       "to look again (%d)",
       target.x, target.y, relocations_);
}

void EscapeMission::start_approach(int target, const Pose2& odom) noexcept {
  target_ = target;
  const Opening& o = memory_[target];
  const double heading = std::atan2(o.direction.y, o.direction.x);
  heading_offset_ = driver_.heading_offset_for(o.width, heading, odom.theta);
  const Vec2 e = o.mid - cfg_.pre_entrance * o.direction;
  enter(EscapePhase::approaching);
  emit(MissionEventKind::state,
       "[escape] approaching opening %d: to (%.2f, %.2f) in front of it, then %s (%.2f m wide, seen %.2f m "
       "deep so far)",
       target, e.x, e.y, heading_offset_ == 0.0 ? "head-on" : "sideways", o.width, std::min(o.reach, 9.99));
}

void EscapeMission::observe_gaps(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  const int n = detector_.detect(scan);
  for (int k = 0; k < n; ++k) {
    const int i = memory_.observe(detector_.gap(k), odom);
    if (i < 0) continue;
    const Opening& o = memory_[i];
    if (o.state == OpeningState::candidate && o.sightings == memory_.params().confirm_detections) {
      const Vec2 rel = rotate(o.mid - position(odom), -odom.theta);
      emit(MissionEventKind::state,
           "[escape] candidate %d: opening %.2f m wide at (%.2f, %.2f), %.2f m away at bearing %.2f rad, "
           "seen %.2f m deep",
           i, o.width, o.mid.x, o.mid.y, norm(rel), std::atan2(rel.y, rel.x), std::min(o.reach, 9.99));
    }
  }
}

// A candidate already seen deep enough, often enough: go there without looking any further.
int EscapeMission::deep_target() const noexcept {
  for (int i = 0; i < memory_.count(); ++i)
    if (memory_[i].state == OpeningState::candidate && memory_.confirmed_deep(i)) return i;
  return -1;
}

void EscapeMission::next_opening(const Pose2& odom) noexcept {
  const int n = memory_.next(position(odom));
  target_ = -1;
  if (n >= 0) {
    start_approach(n, odom);
  } else {
    start_search(odom);
  }
}

void EscapeMission::look_through(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  const Opening& o = memory_[target_];
  const Pose2 to_robot = inverse(odom);
  const double reach = reach_behind(scan, transform(to_robot, o.a), transform(to_robot, o.b), cfg_.gap.edge_margin);
  // A corridor has walls on both sides behind its entrance; an "opening" between a box and a wall
  // has the room behind it.
  CorridorWindow w;
  w.half_width = 0.5 * o.width;
  w.band = 0.15;
  w.s_min = 0.15;
  w.s_max = 1.0;
  w.s_ref = 0.15;
  const Pose2 entrance{o.mid.x, o.mid.y, std::atan2(o.direction.y, o.direction.x)};
  const CorridorFit sides = fit_corridor(scan, compose(to_robot, entrance), w);
  if (!sides.left() || !sides.right()) {
    memory_.judge(target_, OpeningState::dead_end);
    emit(MissionEventKind::state,
         "[escape] not an opening: %d (%.2f m wide at (%.2f, %.2f)) has no walls behind it: moving on", target_,
         o.width, o.mid.x, o.mid.y);
    next_opening(odom);
    return;
  }
  if (reach >= memory_.params().exit_depth) {
    memory_.judge(target_, OpeningState::exit);
    driver_.start(o.mid, o.direction, o.width, heading_offset_);
    enter(EscapePhase::corridor);
    emit(MissionEventKind::state,
         "[escape] corridor: opening %d is the exit (open %.2f m behind its entrance), following the centre "
         "line (%.2f m wide, %s)",
         target_, std::min(reach, 9.99), o.width, heading_offset_ == 0.0 ? "head-on" : "sideways");
    return;
  }
  memory_.judge(target_, OpeningState::dead_end);
  emit(MissionEventKind::state,
       "[escape] dead end: opening %d (%.2f m wide at (%.2f, %.2f)) ends %.2f m behind its entrance: moving on",
       target_, o.width, o.mid.x, o.mid.y, reach);
  next_opening(odom);
}

Twist EscapeMission::go_to(const sensing::ScanPoints& scan, Vec2 e, double speed, double* clear_out) noexcept {
  const double d = norm(e);
  if (clear_out) *clear_out = 1e9;
  if (d < 1e-6) return {};
  Vec2 dir;
  const double clear = free_direction_.choose(scan, e, dir);
  if (clear_out) *clear_out = clear;
  const double need = std::min(d, free_direction_.params().lookahead);
  double v = std::min(speed, 1.0 * d);
  if (clear < need) v *= std::clamp(clear / 0.3, 0.0, 1.0);  // nothing clear far enough: creep
  return {v * dir.x, v * dir.y, 0.0};
}

void EscapeMission::accumulate(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  for (uint32_t i = 0; i < scan.count; i += kCloudStride) {
    cloud_[cloud_next_] = transform(odom, scan.items[i].p);
    cloud_next_ = (cloud_next_ + 1) % cloud_.size();
    cloud_size_ = std::min(cloud_size_ + 1, cloud_.size());
  }
}

Twist EscapeMission::step_phase(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  switch (phase_) {
    case EscapePhase::searching:
      return search(scan, odom);
    case EscapePhase::relocating:
      return relocate(scan, odom);
    case EscapePhase::approaching:
      return approach(scan, odom);
    case EscapePhase::corridor:
      return drive_corridor(scan, odom);
    case EscapePhase::wall_follow:
      return follow_wall(scan, odom);
    case EscapePhase::waiting_for_scan:
    case EscapePhase::done:
      return {};
  }
  return {};
}

// Turning on the spot to look all round, until an opening is deep enough or the turn is done.
Twist EscapeMission::search(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  observe_gaps(scan, odom);
  if (const int d = deep_target(); d >= 0) {
    start_approach(d, odom);
    return {};
  }
  accumulate(scan, odom);
  rotated_ += std::fabs(wrap_angle(odom.theta - last_theta_));
  last_theta_ = odom.theta;
  max_search_rotation_ = std::max(max_search_rotation_, rotated_);
  if (rotated_ >= cfg_.search_angle || now_ - phase_since_ > cfg_.search_timeout_s) {
    // Looked all round: the nearest candidate next, else look again from elsewhere.
    const int n = memory_.next(position(odom));
    if (n >= 0) {
      start_approach(n, odom);
    } else {
      start_relocate(odom);
    }
    return {};
  }
  return {0.0, 0.0, search_dir_ * cfg_.search_turn_rate};
}

// To another place to look from (a box where it meant to go: look from here).
Twist EscapeMission::relocate(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  observe_gaps(scan, odom);
  if (const int d = deep_target(); d >= 0) {
    start_approach(d, odom);
    return {};
  }
  const Vec2 e = rotate(relocate_target_ - position(odom), -odom.theta);
  const double d = norm(e);
  if (d < 0.10 || now_ - phase_since_ > cfg_.relocate_timeout_s) {
    start_search(odom);
    return {};
  }
  Twist turn;
  if (look_first(e, cfg_.max_turn, turn)) return turn;
  double clear = 0.0;
  const Twist t = go_to(scan, e, cfg_.relocate_speed, &clear);
  if (clear < 0.05) {  // a box (or a wall) stands where it meant to look from: look from here
    start_search(odom);
    return {};
  }
  return t;
}

// To the point in front of the target opening, facing it; then a look through it.
Twist EscapeMission::approach(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  observe_gaps(scan, odom);
  const Opening& o = memory_[target_];
  const Vec2 target = o.mid - cfg_.pre_entrance * o.direction;
  const double want = wrap_angle(std::atan2(o.direction.y, o.direction.x) + heading_offset_);
  const Vec2 e = rotate(target - position(odom), -odom.theta);
  const double d = norm(e);
  const double herr = wrap_angle(want - odom.theta);
  if (d < cfg_.approach_tolerance && std::fabs(herr) < cfg_.approach_heading_tolerance) {
    look_through(scan, odom);
    return phase_ == EscapePhase::corridor ? driver_.step(scan, odom) : Twist{};
  }
  if (now_ - phase_since_ > cfg_.approach_timeout_s) {
    memory_.failed(target_);
    emit(MissionEventKind::state, "[escape] could not reach opening %d in %.0f s: trying another", target_,
         cfg_.approach_timeout_s);
    if (o.failures >= 2) memory_.judge(target_, OpeningState::dead_end);
    next_opening(odom);
    return {};
  }
  Twist t;
  if (d > cfg_.approach_tolerance && look_first(e, cfg_.max_turn, t)) return t;
  // Round whatever stands in the way while far; the last bit straight (in front of an opening
  // the way is clear, and the free-direction disc would not fit beside a narrow one).
  t = d > 0.3 ? go_to(scan, e, cfg_.approach_speed) : Twist{};
  if (d <= 0.3 && d > 1e-6) {
    const double v = std::min(cfg_.approach_speed, 1.2 * d);
    t.vx = v * e.x / d;
    t.vy = v * e.y / d;
  }
  if (std::fabs(herr) > 0.6) {  // turn mostly first when far off the heading
    t.vx *= 0.3;
    t.vy *= 0.3;
  }
  t.w = std::clamp(1.5 * herr, -cfg_.max_turn, cfg_.max_turn);
  return t;
}

// The corridor driver, bends told, until past the finish.
Twist EscapeMission::drive_corridor(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  const int bends = driver_.bends();
  const Twist t = driver_.step(scan, odom);
  if (driver_.bends() != bends) {
    const Pose2 ax = driver_.axis();
    emit(MissionEventKind::state,
         "[escape] corridor: a bend after %.2f m, the next leg from (%.2f, %.2f) heading %.2f rad, %s",
         driver_.progress(), ax.x, ax.y, ax.theta, driver_.sideways() ? "sideways" : "head-on");
  }
  if (driver_.finished()) {
    enter(EscapePhase::done);
    emit(MissionEventKind::success, "[escape] escaped: %.2f m along the corridor (%d bend%s), stopped after %.1f s",
         driver_.progress(), driver_.bends(), driver_.bends() == 1 ? "" : "s", now_ - start_time_);
    return {};
  }
  return t;
}

// The seed's wall follower, until it escapes or gives up (then the gap strategy).
Twist EscapeMission::follow_wall(const sensing::ScanPoints& scan, const Pose2& odom) noexcept {
  const Twist t = wall_follower_.step(scan, odom, now_, now_ns_, event_seq_, out_.events);
  if (wall_follower_.phase() == WallFollowPhase::done) {
    enter(EscapePhase::done);
    emit(MissionEventKind::success,
         "[escape] escaped (wall-follow): %.2f m into the corridor, "
         "stopped after %.1f s",
         wall_follower_.driver().progress(), now_ - start_time_);
    return {};
  }
  if (wall_follower_.phase() == WallFollowPhase::gave_up) {
    emit(MissionEventKind::state, "[escape] wall-follow found no exit: falling back to the gap strategy");
    start_search(odom);
    return {};
  }
  return t;
}

Twist EscapeMission::idle_guard(Twist cmd, const Pose2& odom) noexcept {
  if (norm(position(odom) - position(still_ref_)) > 0.03 ||
      std::fabs(wrap_angle(odom.theta - still_ref_.theta)) > 0.05) {
    still_ref_ = odom;
    still_since_ = now_;
  }
  if (std::hypot(cmd.vx, cmd.vy) > 0.02) last_motion_ = cmd;
  if (idle_move_until_ > now_) return idle_move_;
  if (now_ - still_since_ < cfg_.idle_limit_s) return cmd;
  // Back along the last translation (the way just travelled is free), else a slow turn.
  const double v = std::hypot(last_motion_.vx, last_motion_.vy);
  idle_move_ = v > 0.01 ? Twist{-0.08 * last_motion_.vx / v, -0.08 * last_motion_.vy / v, 0.0} : Twist{0.0, 0.0, 0.3};
  idle_move_until_ = now_ + 1.0;
  emit(MissionEventKind::state, "[escape] no motion for %.0f s: small safe move", now_ - still_since_);
  still_since_ = now_;
  return idle_move_;
}

}  // namespace pp::mission
