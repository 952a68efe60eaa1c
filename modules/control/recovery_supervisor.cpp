// Stuck detection, the escalation ladder with budgets, and the idle guard.
#include "control/recovery_supervisor.hpp"

#include <algorithm>
#include <cmath>

namespace pp::control {

namespace {
constexpr double kTwoPi = 2.0 * kPi;
}  // namespace

const char* to_string(RecoveryLevel level) noexcept {
  switch (level) {
    case RecoveryLevel::none:
      return "none";
    case RecoveryLevel::clear_obstacles:
      return "clear_obstacles";
    case RecoveryLevel::rotate:
      return "rotate";
    case RecoveryLevel::back_off:
      return "back_off";
    case RecoveryLevel::alternative_route:
      return "alternative_route";
    case RecoveryLevel::wait_dynamic:
      return "wait_dynamic";
    case RecoveryLevel::failed:
      return "failed";
  }
  return "?";
}

RecoverySupervisor::RecoverySupervisor(const RecoveryConfig& config) : config_(config) {}

void RecoverySupervisor::reset(double now_s) noexcept {
  started_ = true;
  last_now_ = now_s;
  have_metric_ = false;
  last_progress_ = now_s;
  blocked_since_ = -1.0;
  level_ = RecoveryLevel::none;
  level_since_ = now_s;
  recovery_time_ = 0.0;
  recoveries_ = 0;
  flip_count_ = 0;
  last_sign_vx_ = 0;
  last_sign_w_ = 0;
  last_move_ = now_s;
  nudging_ = false;
}

void RecoverySupervisor::note_flip(const Twist& cmd, double now) noexcept {
  auto check = [&](double v, double dead, int& last) {
    const int s = v > dead ? 1 : (v < -dead ? -1 : 0);
    if (s == 0) return;
    if (last != 0 && s != last) flip_times_[flip_count_++ % kFlipRing] = now;
    last = s;
  };
  check(cmd.vx, 0.02, last_sign_vx_);
  check(cmd.w, 0.1, last_sign_w_);
}

int RecoverySupervisor::flips_since(double t) const noexcept {
  int n = 0;
  const int stored = std::min(flip_count_, kFlipRing);
  for (int i = 0; i < stored; ++i) n += flip_times_[i] >= t ? 1 : 0;
  return n;
}

// Recovery motions keep the body at the stop clearance, or, when it is already closer, no closer
// than it is now (sliding along a wall at 5 cm is allowed, approaching it is not). Points inside the
// body cannot be real (stale memory) and are ignored. Rotations are checked every 0.05 rad (at most
// 1.2 cm of corner travel), translations every 5 mm: control/clear_motion.hpp.
ClearMotion RecoverySupervisor::clear_motion(const RecoveryInput& in) const noexcept {
  return {config_.footprint, config_.stop_clearance, in.points, in.point_count};
}

bool RecoverySupervisor::pick_back_off(const RecoveryInput& in, Vec2& dir) const noexcept {
  Vec2 p;
  if (!clear_motion(in).nearest_point(false, &p) || norm(p) < 1e-9) return false;
  const Vec2 away = (-1.0 / norm(p)) * p;
  double best = -1e300;
  bool ok = false;
  for (int k = 0; k < 16; ++k) {
    const double ang = wrap_angle(k * kPi / 8.0);
    const Vec2 d{std::cos(ang), std::sin(ang)};
    const double along = dot(d, away);
    if (along < -1e-9) continue;                         // never towards the obstacle
    if (std::fabs(ang) > config_.blind_angle) continue;  // the laser does not see behind
    const double score = along;
    if (score <= best) continue;
    if (!clear_motion(in).straight_clear(d, config_.back_off_distance)) continue;
    best = score;
    dir = d;
    ok = true;
  }
  return ok;
}

bool RecoverySupervisor::pick_nudge(const RecoveryInput& in, Twist& motion) const noexcept {
  // Forward first (the requirement), then sideways, then a small turn.
  const Vec2 dirs[3] = {{1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
  for (const Vec2& d : dirs) {
    if (clear_motion(in).straight_clear(d, config_.nudge_distance + 0.02)) {
      motion = {config_.nudge_speed * d.x, config_.nudge_speed * d.y, 0.0};
      return true;
    }
  }
  for (double dir : {1.0, -1.0}) {
    if (clear_motion(in).rotation_clear(dir, kTurnLook)) {
      motion = {0.0, 0.0, dir * 0.5};
      return true;
    }
  }
  return false;
}

void RecoverySupervisor::enter(RecoveryLevel level, const RecoveryInput& in, RecoveryOutput& out) noexcept {
  level_ = level;
  level_since_ = in.now_s;
  level_start_pose_ = in.pose;
  switch (level) {
    case RecoveryLevel::none:
      return;
    case RecoveryLevel::clear_obstacles:
      out.clear_obstacles = true;
      break;
    case RecoveryLevel::rotate:
      if (clear_motion(in).rotation_clear(1.0, kTurnLook))
        rotate_dir_ = 1.0;
      else if (clear_motion(in).rotation_clear(-1.0, kTurnLook))
        rotate_dir_ = -1.0;
      else
        return advance_level(in, out);  // not safe: skip
      rotated_ = 0.0;
      break;
    case RecoveryLevel::back_off:
      if (!pick_back_off(in, back_dir_)) return advance_level(in, out);
      break;
    case RecoveryLevel::alternative_route: {
      out.request_alternative = true;
      Vec2 local{config_.block_ahead, 0.0};
      clear_motion(in).nearest_point(true, &local);
      out.block_point = transform(in.pose, local);
      break;
    }
    case RecoveryLevel::wait_dynamic:
      if (!(in.local.nearest_dynamic <= config_.dynamic_near)) return advance_level(in, out);
      break;
    case RecoveryLevel::failed:
      return;
  }
  ++recoveries_;
}

void RecoverySupervisor::advance_level(const RecoveryInput& in, RecoveryOutput& out) noexcept {
  const RecoveryLevel next = level_ == RecoveryLevel::failed ? RecoveryLevel::failed
                                                             : static_cast<RecoveryLevel>(static_cast<int>(level_) + 1);
  enter(next, in, out);
}

// Long on purpose: the escalation ladder's decisions for one cycle, read top to bottom in the order
// they take effect (a new goal resets, progress is measured, a blocked planner escalates, the level's
// command, the idle guard last); each branch is short.
// NOLINTNEXTLINE(readability-function-size)
RecoveryOutput RecoverySupervisor::step(const RecoveryInput& in) noexcept {
  RecoveryOutput out;
  const double now = in.now_s;
  if (!started_) {
    reset(now);
    last_now_ = now - config_.period_s;
    goal_id_ = in.goal_id;
    path_seq_ = in.path_seq;
  }
  if (in.goal_id != goal_id_) {
    reset(now);
    goal_id_ = in.goal_id;
    path_seq_ = in.path_seq;
  }
  const double dt = std::clamp(now - last_now_, 0.0, 0.5);
  last_now_ = now;
  const bool moving = speed(in.velocity) > config_.still_speed || std::fabs(in.velocity.w) > config_.still_turn;
  if (moving) last_move_ = now;
  const double cap = in.local.speed_cap > 0.0 ? in.local.speed_cap : config_.limits.max_speed;
  auto command = [&](const Twist& desired) {
    out.override_command = true;
    out.cmd = limit_twist(desired, in.velocity, dt, config_.limits, cap);
  };

  if (!in.goal_active) {
    level_ = RecoveryLevel::none;
    have_metric_ = false;
    blocked_since_ = -1.0;
  } else if (level_ != RecoveryLevel::failed) {
    // Progress towards the goal.
    const double m = in.local.distance_to_goal + 0.2 * std::fabs(in.local.heading_error);
    if (in.path_seq != path_seq_) {
      path_seq_ = in.path_seq;
      if (have_metric_ && m > best_metric_ + config_.progress_step) best_metric_ = m;  // a longer route
    }
    if (!have_metric_) {
      have_metric_ = true;
      best_metric_ = m;
      last_progress_ = now;
    }
    const double step = std::clamp(0.25 * best_metric_, 0.005, config_.progress_step);
    const bool arrived = in.local.status == LocalStatus::arrived;
    if (arrived || m < best_metric_ - step) {
      best_metric_ = std::min(best_metric_, m);
      last_progress_ = now;
      level_ = RecoveryLevel::none;  // real progress: the ladder starts over
      flip_count_ = 0;
    }
    if (in.local.status == LocalStatus::blocked) {
      if (blocked_since_ < 0.0) blocked_since_ = now;
    } else {
      blocked_since_ = -1.0;
    }
    const bool dynamic_near = in.local.nearest_dynamic <= config_.dynamic_near;
    const double patience = dynamic_near ? config_.dynamic_patience_s : 0.0;
    if (level_ == RecoveryLevel::none) {
      note_flip(in.local.cmd, now);
      const bool no_progress = now - last_progress_ >= config_.no_progress_s + patience;
      const bool blocked = blocked_since_ >= 0.0 && now - blocked_since_ >= config_.blocked_s + patience;
      const bool oscillating = flips_since(now - config_.oscillation_window_s) >= config_.oscillation_flips &&
                               now - last_progress_ >= 0.5 * config_.oscillation_window_s;
      if (!arrived && (no_progress || blocked || oscillating)) enter(RecoveryLevel::clear_obstacles, in, out);
    } else {
      recovery_time_ += dt;
      if (recovery_time_ >= config_.total_budget_s) {
        level_ = RecoveryLevel::failed;
      } else {
        const double elapsed = now - level_since_;
        switch (level_) {
          case RecoveryLevel::clear_obstacles:
            if (elapsed >= config_.clear_budget_s) advance_level(in, out);
            break;
          case RecoveryLevel::rotate:
            rotated_ += std::fabs(in.velocity.w) * dt;
            if (elapsed >= config_.rotate_budget_s || rotated_ >= kTwoPi ||
                !clear_motion(in).rotation_clear(rotate_dir_, kTurnLook)) {
              advance_level(in, out);
            }
            break;
          case RecoveryLevel::back_off: {
            const double moved = norm(position(in.pose) - position(level_start_pose_));
            if (elapsed >= config_.back_off_budget_s || moved >= config_.back_off_distance ||
                !clear_motion(in).straight_clear(back_dir_, 0.03)) {
              advance_level(in, out);
            }
            break;
          }
          case RecoveryLevel::alternative_route:
            if (elapsed >= config_.alternative_budget_s) advance_level(in, out);
            break;
          case RecoveryLevel::wait_dynamic:
            if (elapsed >= config_.wait_budget_s) advance_level(in, out);
            break;
          default:
            break;
        }
      }
      // The command of the level now in force (it may have just changed).
      switch (level_) {
        case RecoveryLevel::rotate:
          command({0.0, 0.0, rotate_dir_ * config_.rotate_speed});
          break;
        case RecoveryLevel::back_off:
          command({config_.back_off_speed * back_dir_.x, config_.back_off_speed * back_dir_.y, 0.0});
          break;
        case RecoveryLevel::wait_dynamic:
          command({});
          break;
        default:
          break;
      }
    }
  }
  if (level_ == RecoveryLevel::failed) command({});

  // Idle guard: never stand still longer than idle_limit_s.
  out.stationary_s = now - last_move_;
  if (in.idle_guard) {
    if (nudging_ && now >= nudge_until_) nudging_ = false;
    if (!nudging_ && out.stationary_s >= config_.idle_limit_s) {
      if (pick_nudge(in, nudge_motion_)) {
        nudging_ = true;
        const double v = std::max(speed(nudge_motion_), 1e-3);
        nudge_until_ = now + (speed(nudge_motion_) > 0.0 ? config_.nudge_distance / v : 0.3 / 0.5) + 0.05;
      } else {
        out.nudge_impossible = true;
      }
    }
    if (nudging_) {
      command(nudge_motion_);
      out.nudging = true;
    }
  } else {
    nudging_ = false;
  }

  out.level = level_;
  out.failed = level_ == RecoveryLevel::failed;
  out.recoveries = recoveries_;
  out.recovery_time_s = recovery_time_;
  return out;
}

}  // namespace pp::control
