// Sampling, sweeping and scoring of the local planner, and the final-approach pose controller.
#include "control/local_planner.hpp"

#include <algorithm>
#include <cmath>

#include "control/clear_motion.hpp"
#include "control/room_to_turn.hpp"

namespace pp::control {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPointDecimation = 0.01;  // m: consecutive points closer than this add little (error <= 5 mm)
constexpr double kStopMargin = 0.05;       // s: extra time a trajectory must stay clear
constexpr double kFineStep = 0.003;        // m of body motion between samples while admissibility is at stake
}  // namespace

const char* to_string(LocalStatus status) noexcept {
  switch (status) {
    case LocalStatus::idle:
      return "idle";
    case LocalStatus::following:
      return "following";
    case LocalStatus::final_approach:
      return "final_approach";
    case LocalStatus::arrived:
      return "arrived";
    case LocalStatus::blocked:
      return "blocked";
  }
  return "?";
}

LocalPlanner::LocalPlanner(const LocalPlannerConfig& config) : config_(config) {
  reach_ = config_.limits.max_speed * config_.horizon_s + config_.footprint.circumradius() +
           config_.preferred_clearance + 0.05;
  buckets_per_side_ = std::max(1, static_cast<int>(std::ceil(2.0 * reach_ / kBucket)));
  bucket_start_.assign(static_cast<size_t>(buckets_per_side_) * buckets_per_side_ + 1, 0u);
  bucket_fill_.assign(bucket_start_.size(), 0u);
}

double LocalPlanner::clearance_at(const Pose2& pose, double cap) const noexcept {
  const int nb = buckets_per_side_;
  const double r = config_.footprint.circumradius() + cap;
  auto index = [&](double v) { return std::clamp(static_cast<int>(std::floor((v + reach_) / kBucket)), 0, nb - 1); };
  const int x0 = index(pose.x - r), x1 = index(pose.x + r), y0 = index(pose.y - r), y1 = index(pose.y + r);
  double c = cap;
  for (int by = y0; by <= y1; ++by) {
    // The buckets of one row are contiguous in points_.
    const uint32_t begin = bucket_start_[by * nb + x0], end = bucket_start_[by * nb + x1 + 1];
    if (end <= begin) continue;
    c = have_offsets_ ? footprint_clearance(config_.footprint, pose, points_ + begin, offsets_ + begin, end - begin, c)
                      : footprint_clearance(config_.footprint, pose, points_ + begin, end - begin, c);
  }
  return c;
}

void LocalPlanner::set_path(const msgs::Path& path) noexcept {
  tracker_.set(path);
  have_progress_ = false;
}

void LocalPlanner::clear_path() noexcept {
  tracker_.clear();
  have_progress_ = false;
}

void LocalPlanner::reset() noexcept {
  have_progress_ = false;
  final_ = false;
  arrived_ = false;
  s_ = 0.0;
}

LocalPlanner::Sweep LocalPlanner::sweep(const Twist& v, double horizon, double need, double dt) const noexcept {
  const double vp = speed(v) + std::fabs(v.w) * config_.footprint.circumradius();
  Sweep s{kInf, clear_eff_};
  if (vp < 1e-9) return s;
  const double cap = config_.preferred_clearance;
  // Conservative advancement: from clearance c no body point can come closer than the threshold
  // within (c - threshold) / vp seconds. Until `need` (what admissibility depends on) the step is
  // never more than kFineStep of body motion, so a contact between samples is missed by at most
  // that; after it, steps are coarser and a trajectory within check_resolution counts as colliding.
  double c = std::min(clear_eff_, cap);
  double t = 0.0;
  for (int guard = 0; guard < 400; ++guard) {
    const bool fine = t < need;
    const double floor = fine ? kFineStep : config_.check_resolution;
    if (t > 0.0 && (fine ? c < threshold_ : c < threshold_ + config_.check_resolution)) {
      s.t_collide = t;
      return s;
    }
    // Fine steps also never skip the next cycle's pose: the pose actually reached must not be closer.
    t += fine && c - threshold_ < kFineStep ? std::min(kFineStep / vp, dt) : std::max(c - threshold_, floor) / vp;
    if (t > horizon) return s;
    c = clearance_at(integrate_twist(v, t), cap);
    s.c_min = std::min(s.c_min, c);
  }
  s.t_collide = t;  // too many steps: treat the rest as blocked
  return s;
}

double LocalPlanner::need_time(const Twist& v, double dt) const noexcept {
  // Braking both translation and rotation proportionally retraces the same arc: it covers the
  // first dt + T/2 seconds of it, T the braking time.
  const double t_brake = std::max(speed(v) / config_.limits.accel, std::fabs(v.w) / config_.limits.turn_accel);
  return dt + 0.5 * t_brake + kStopMargin;
}

bool LocalPlanner::admissible(const Twist& v, const Sweep& s, double dt) const noexcept {
  return s.t_collide >= need_time(v, dt);
}

void LocalPlanner::remember(Vec2 p) noexcept {
  if (trail_count_ > 0 && norm(p - trail_[(trail_head_ + kTrail - 1) % kTrail]) < config_.trail_spacing) return;
  trail_[trail_head_] = p;
  trail_head_ = (trail_head_ + 1) % kTrail;
  trail_count_ = std::min(trail_count_ + 1, kTrail);
}

bool LocalPlanner::blind(const Twist& v, const Pose2& pose) const noexcept {
  const double sp = speed(v);
  if (sp <= 0.02 || std::fabs(std::atan2(v.vy, v.vx)) <= config_.blind_angle) return false;
  if (sp > config_.blind_speed) return true;
  // Backing up is fine towards where the body just was: the newest trail point at least
  // trail_lookback away, within trail_cone of the motion's direction (map frame).
  const Vec2 pos = position(pose);
  const Vec2 dir = rotate({v.vx / sp, v.vy / sp}, pose.theta);
  for (uint32_t k = 1; k <= trail_count_; ++k) {
    const Vec2 q = trail_[(trail_head_ + kTrail - k) % kTrail];
    const double d = norm(q - pos);
    if (d < config_.trail_lookback) continue;
    return dot((1.0 / d) * (q - pos), dir) < std::cos(config_.trail_cone);
  }
  return true;  // no trail yet (just started): behind is unknown
}

namespace {

// The gap from the footprint to a tracked object's box whose centre is at c (robot frame; the box's
// sides lie along the map's axes, which are turned by map_theta from the robot's): the distance
// from the footprint to the centre less the box's reach towards the footprint (its support along
// that direction). Never more than the true gap (the footprint lies on its side of the plane
// through its nearest point), equal to it for a box face to face with the body (a trolley beside
// it), and for a person (a disc, tracked as a square of its diameter) coming along the map's axes,
// as in a hallway; on a diagonal it under-states a disc's gap by at most 41 % of its radius.
// Negative when they overlap.
double box_gap(const Footprint& f, Vec2 c, double map_theta, double hx, double hy) noexcept {
  const Vec2 q{std::clamp(c.x, f.x_min, f.x_max), std::clamp(c.y, f.y_min, f.y_max)};
  const Vec2 e = c - q;
  const double d = norm(e);
  if (d < 1e-9) return -std::hypot(hx, hy);  // the centre within the body
  const Vec2 u = rotate((1.0 / d) * e, map_theta);
  return d - (hx * std::fabs(u.x) + hy * std::fabs(u.y));
}

}  // namespace

double LocalPlanner::dynamic_cost(const Twist& u, double t_move) const noexcept {
  if (n_dynamic_ == 0 || !(config_.dynamic_keep > 0.0)) return 0.0;
  constexpr int kSteps = 15;
  const double horizon = std::max(config_.dynamic_horizon_s, 1e-3);
  double worst = 0.0;
  for (int j = 0; j <= kSteps; ++j) {
    const double tau = horizon * j / kSteps;
    const Pose2 p = integrate_twist(u, std::min(tau, t_move));
    const Pose2 inv = inverse(p);
    // A contact soon leaves less time to react than one at the horizon's end.
    const double urgency = 1.0 - 0.5 * tau / horizon;
    for (uint32_t i = 0; i < n_dynamic_; ++i) {
      const Dynamic& d = dynamic_[i];
      const double gap =
          box_gap(config_.footprint, transform(inv, d.p + tau * d.v), dynamic_theta_ + p.theta, d.hx, d.hy);
      worst = std::max(worst, urgency * (config_.dynamic_keep - gap) / config_.dynamic_keep);
    }
  }
  return worst;
}

double LocalPlanner::intent_dynamic_cost(const Twist& v, const Twist& vel, double dt, double cap) const noexcept {
  // Where the sample leads when its change of velocity is carried on: a step aside is judged as
  // the step, not as the first 2 cm of it.
  const double k = config_.dynamic_react_s / dt;
  const Twist intent =
      limit_twist({vel.vx + k * (v.vx - vel.vx), vel.vy + k * (v.vy - vel.vy), vel.w + k * (v.w - vel.w)}, vel,
                  config_.dynamic_react_s, config_.limits, cap);
  const Sweep si = sweep(intent, config_.horizon_s, 0.0, dt);
  return dynamic_cost(intent, std::min(si.t_collide, config_.horizon_s));
}

double LocalPlanner::wanted_heading(double s, double goal_theta, double goal_gap) const noexcept {
  // Along the path, face along it (the laser looks ahead); over the last heading_blend metres turn
  // smoothly towards the goal's heading, where there is room to turn.
  const double tangent = tracker_.heading_at(s + 0.3);
  const double left = tracker_.length() - s + goal_gap;
  if (left >= config_.heading_blend || config_.heading_blend <= 0.0) return tangent;
  const double x = std::clamp(1.0 - left / config_.heading_blend, 0.0, 1.0);
  const double alpha = x * x * (3.0 - 2.0 * x);
  return wrap_angle(tangent + alpha * wrap_angle(goal_theta - tangent));
}

double LocalPlanner::wrapped_pursuit_heading(double goal_theta, double goal_gap) const noexcept {
  return wanted_heading(s_ + 0.5 * config_.lookahead - 0.3, goal_theta, goal_gap);
}

// Long on purpose: one control cycle in order (inputs sanitized, the points bucketed with their
// offsets, people in the robot frame, no pose, path tracking, final approach, the sampled search);
// each part is a call or a few lines, and they share the cycle's frames and clearances.
// NOLINTNEXTLINE(readability-function-size)
LocalOutput LocalPlanner::step(const LocalInput& in) noexcept {
  LocalOutput out;
  const double dt = (std::isfinite(in.dt) && in.dt > 0.0) ? in.dt : config_.period_s;
  const Twist vel = (std::isfinite(in.velocity.vx) && std::isfinite(in.velocity.vy) && std::isfinite(in.velocity.w))
                        ? in.velocity
                        : Twist{};
  const bool pose_ok = std::isfinite(in.pose.x) && std::isfinite(in.pose.y) && std::isfinite(in.pose.theta) &&
                       std::isfinite(in.goal.x) && std::isfinite(in.goal.y) && std::isfinite(in.goal.theta);

  // Points: finite, within reach of any trajectory plus the clearance that matters, decimated, and
  // bucketed on a coarse grid so each sweep sample only looks at the points near it.
  const int nb = buckets_per_side_;
  uint32_t n = 0;
  Vec2 last{1e300, 1e300};
  std::fill(bucket_start_.begin(), bucket_start_.end(), 0u);
  for (uint32_t i = 0; in.points && i < in.point_count && n < kMaxPoints; ++i) {
    const Vec2 p = in.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (std::fabs(p.x) >= reach_ || std::fabs(p.y) >= reach_ || norm(p) > reach_) continue;
    if (norm(p - last) < kPointDecimation) continue;
    // Inside the body cannot be an obstacle (a stale remembered point, a person the simulator lets
    // walk through): dropped. Kept, at the stop clearance, it failed the sweep's coarse check after
    // need_time on every motion, whose collision cost then held the robot still (hospital_crowd
    // seed 8 stood 13 s on a line of such points in L3's doorway).
    if (distance_to_footprint(config_.footprint, p) <= 0.0) continue;
    const int bx = std::min(nb - 1, static_cast<int>((p.x + reach_) / kBucket));
    const int by = std::min(nb - 1, static_cast<int>((p.y + reach_) / kBucket));
    scratch_[n] = p;
    scratch_bucket_[n] = static_cast<uint32_t>(by * nb + bx);
    ++bucket_start_[scratch_bucket_[n] + 1];
    ++n;
    last = p;
  }
  for (size_t b = 1; b < bucket_start_.size(); ++b) bucket_start_[b] += bucket_start_[b - 1];
  std::copy(bucket_start_.begin(), bucket_start_.end() - 1, bucket_fill_.begin());
  for (uint32_t i = 0; i < n; ++i) points_[bucket_fill_[scratch_bucket_[i]]++] = scratch_[i];
  n_points_ = n;
  // A point already closer than the stop clearance (a person stepped close, a stale map cell) may
  // not come any closer, every other point must stay at the stop clearance: per-point offsets.
  threshold_ = config_.stop_clearance;
  have_offsets_ = false;
  clear_now_ = 1.0;
  for (uint32_t i = 0; i < n_points_; ++i) {
    const double d = distance_to_footprint(config_.footprint, points_[i]);
    clear_now_ = std::min(clear_now_, d);
    offsets_[i] = std::max(0.0, config_.stop_clearance - d);
    have_offsets_ = have_offsets_ || offsets_[i] > 0.0;
  }
  clear_eff_ = clearance_at(Pose2{}, 1.0);
  out.clearance = clear_now_;

  // Dynamic objects, in the robot frame.
  n_dynamic_ = 0;
  dynamic_theta_ = pose_ok ? in.pose.theta : 0.0;
  double nearest = kInf;
  if (in.obstacles && pose_ok) {
    const uint32_t n = std::min<uint32_t>(in.obstacles->count, msgs::Obstacles::kMaxObstacles);
    const Pose2 inv = inverse(in.pose);
    for (uint32_t i = 0; i < n; ++i) {
      const msgs::Obstacle& o = in.obstacles->items[i];
      if (!o.dynamic || !std::isfinite(o.x) || !std::isfinite(o.y)) continue;
      Dynamic d;
      d.p = transform(inv, {o.x, o.y});
      d.v = std::isfinite(o.vx) && std::isfinite(o.vy) ? rotate({o.vx, o.vy}, -in.pose.theta) : Vec2{};
      d.r = std::max(0.05, 0.5 * std::hypot(o.length, o.width));
      d.hx = std::max(0.025, 0.5 * o.length);
      d.hy = std::max(0.025, 0.5 * o.width);
      if (norm(d.p) > 4.0) continue;
      nearest = std::min(nearest, distance_to_footprint(config_.footprint, d.p) - d.r);
      dynamic_[n_dynamic_++] = d;
    }
  }
  out.nearest_dynamic = nearest;
  out.speed_cap = nearest <= config_.dynamic_slow_radius ? std::min(config_.dynamic_speed_cap, config_.limits.max_speed)
                                                         : config_.limits.max_speed;
  if (!pose_ok) {
    out.cmd = limit_twist({}, vel, dt, config_.limits, out.speed_cap);
    out.status = LocalStatus::blocked;
    return out;
  }

  const Vec2 pos = position(in.pose);
  remember(pos);
  const double d_goal = norm(position(in.goal) - pos);
  out.heading_error = wrap_angle(in.goal.theta - in.pose.theta);
  double remaining = 0.0;
  if (!tracker_.empty()) {
    Projection pr =
        have_progress_ ? tracker_.project(pos, s_ - 0.3, s_ + 1.5) : tracker_.project(pos, 0.0, tracker_.length());
    if (have_progress_ && pr.distance > 1.0) pr = tracker_.project(pos, 0.0, tracker_.length());
    s_ = pr.s;
    have_progress_ = true;
    remaining = tracker_.length() - s_;
    out.distance_to_goal = remaining + norm(position(in.goal) - tracker_.end());
  } else {
    out.distance_to_goal = d_goal;
  }
  out.progress = s_;

  const bool path_done = tracker_.empty() || remaining <= 0.15;
  const bool enter = (d_goal <= config_.final_approach_max && path_done) ||
                     (d_goal <= config_.final_approach_radius && remaining <= config_.final_approach_radius + 0.2);
  if (final_ && d_goal > config_.final_approach_max + 0.2) final_ = false;
  if (!final_ && enter) final_ = true;
  if (!final_) arrived_ = false;

  if (final_) {
    final_step(in, dt, out);
  } else if (tracker_.empty()) {
    out.cmd = limit_twist({}, vel, dt, config_.limits, out.speed_cap);
    out.status = LocalStatus::idle;
  } else {
    follow_step(in, dt, out);
  }
  return out;
}

void LocalPlanner::final_step(const LocalInput& in, double dt, LocalOutput& out) noexcept {
  const Twist vel = in.velocity;
  const double tol_xy = in.tolerance_xy > 0.0 ? in.tolerance_xy : config_.tolerance_xy;
  const double tol_th = in.tolerance_theta > 0.0 ? in.tolerance_theta : config_.tolerance_theta;
  const Vec2 e_map = position(in.goal) - position(in.pose);
  const double d = norm(e_map);
  const double herr = out.heading_error;
  // Arrival, with a little hysteresis so the status does not chatter at the tolerance's edge.
  const double widen = arrived_ ? 2.0 : 1.0;
  const bool still = speed(vel) <= config_.arrive_speed && std::fabs(vel.w) <= config_.arrive_turn;
  if (d <= widen * tol_xy && std::fabs(herr) <= widen * tol_th && (still || arrived_)) {
    arrived_ = true;
    out.cmd = limit_twist({}, vel, dt, config_.limits, out.speed_cap);
    out.status = LocalStatus::arrived;
    return;
  }
  arrived_ = false;
  const double a = config_.limits.accel, aw = config_.limits.turn_accel;
  double v_mag = std::min({config_.final_speed, config_.final_gain * d, std::sqrt(2.0 * a * 0.6 * d)});
  v_mag = std::min(v_mag, 0.05 + 1.5 * std::max(0.0, clear_now_ - config_.stop_clearance));  // slow near things
  Twist desired;
  double turn = herr;  // the rotation wanted: towards the goal's heading, unless ...
  if (d > 1e-9) {
    const Vec2 dir = rotate((1.0 / d) * e_map, -in.pose.theta);
    desired.vx = v_mag * dir.x;
    desired.vy = v_mag * dir.y;
    const double bearing = std::atan2(dir.y, dir.x);
    if (std::fabs(bearing) > config_.blind_angle) {
      // The goal is behind: slowly and only back along the trail; otherwise turn until it is in
      // view (then drive, then turn to the goal's heading at the goal).
      const double k = std::min(1.0, config_.blind_speed / std::max(v_mag, 1e-9));
      desired.vx *= k;
      desired.vy *= k;
      if (blind(desired, in.pose)) {
        desired.vx = desired.vy = 0.0;
        turn = bearing - std::copysign(config_.blind_angle - 0.2, bearing);
      }
    }
  }
  const double w_mag = std::min(
      {config_.final_turn, config_.final_turn_gain * std::fabs(turn), std::sqrt(2.0 * aw * 0.6 * std::fabs(turn))});
  desired.w = turn >= 0.0 ? w_mag : -w_mag;
  out.status = LocalStatus::final_approach;
  if (desired.vx == 0.0 && desired.vy == 0.0) {
    // Turning first, the goal behind: either way round will do, and when neither is clear a slow
    // step away from what blocks the turn makes room. Its translation alone, zero, stood for good:
    // hospital_crowd seed 5 stood 400 s 0.45 m from cabinet 4, a wall 8 cm off a rear corner.
    const ClearMotion clear{config_.footprint, config_.stop_clearance, points_, n_points_};
    const RoomToTurnConfig room{kTurnLook, config_.blind_speed, 0.1, config_.blind_angle};
    desired = room_to_turn(desired, clear, room);
  }
  // The first admissible of: the command, its translation alone (reaching the goal often frees the
  // turn), its rotation alone, then smaller fractions of it (the goal may be close to a cabinet).
  const Twist candidates[6] = {desired,
                               {desired.vx, desired.vy, 0.0},
                               {0.0, 0.0, desired.w},
                               {0.6 * desired.vx, 0.6 * desired.vy, 0.6 * desired.w},
                               {0.3 * desired.vx, 0.3 * desired.vy, 0.3 * desired.w},
                               {0.1 * desired.vx, 0.1 * desired.vy, 0.1 * desired.w}};
  for (const Twist& k : candidates) {
    const Twist c = limit_twist(k, vel, dt, config_.limits, out.speed_cap);
    ++out.samples;
    if (admissible(c, sweep(c, config_.horizon_s, need_time(c, dt), dt), dt)) {
      ++out.admissible;
      out.cmd = c;
      return;
    }
  }
  out.cmd = limit_twist({}, vel, dt, config_.limits, out.speed_cap);
  out.status = LocalStatus::blocked;
}

void LocalPlanner::follow_step(const LocalInput& in, double dt, LocalOutput& out) noexcept {
  const Twist vel = in.velocity;
  const MotionLimits& lim = config_.limits;
  const Vec2 pos = position(in.pose);
  const double a = lim.accel;
  // Speed profile towards the goal so the final approach starts at a speed it can brake from.
  const double cap = std::min(out.speed_cap, std::max(0.05, std::sqrt(2.0 * a * 0.7 * out.distance_to_goal)));
  out.speed_cap = cap;

  // Pursuit sample: towards the carrot, facing along the path.
  const Vec2 carrot = tracker_.point_at(s_ + config_.lookahead);
  const double goal_gap = norm(position(in.goal) - tracker_.end());
  const double heading_des = wrapped_pursuit_heading(in.goal.theta, goal_gap);
  Twist pursuit;
  {
    const Vec2 e = carrot - pos;
    const double l = norm(e);
    if (l > 1e-9) {
      const Vec2 dir = rotate((1.0 / l) * e, -in.pose.theta);
      pursuit.vx = cap * dir.x;
      pursuit.vy = cap * dir.y;
    }
    pursuit.w = std::clamp(2.0 * wrap_angle(heading_des - in.pose.theta), -lim.max_turn, lim.max_turn);
  }
  const Twist pursuit_in_window = limit_twist(pursuit, vel, dt, lim, cap);

  // Candidate set: translations {stay, 8 directions at full acceleration, pursuit} x rotations
  // {w-, w, w+, pursuit's}, plus the full brake.
  const double dv = a * dt, dw = lim.turn_accel * dt;
  Vec2 trans[10];
  int nt = 0;
  trans[nt++] = {vel.vx, vel.vy};
  for (int k = 0; k < 8; ++k) {
    const double ang = k * kPi / 4.0;
    trans[nt++] = {vel.vx + dv * std::cos(ang), vel.vy + dv * std::sin(ang)};
  }
  trans[nt++] = {pursuit_in_window.vx, pursuit_in_window.vy};
  const double rots[4] = {vel.w - dw, vel.w, vel.w + dw, pursuit_in_window.w};

  const double t_score = config_.score_horizon_s;
  const double s_max = s_ + lim.max_speed * t_score + 0.5;
  double best_cost = kInf;
  Twist best = limit_twist({}, vel, dt, lim, cap);  // the brake, if nothing else is admissible
  auto consider = [&](const Twist& raw) {
    const Twist v = limit_twist(raw, vel, dt, lim, cap);
    ++out.samples;
    if (blind(v, in.pose)) return;
    const Sweep sw = sweep(v, config_.horizon_s, need_time(v, dt), dt);
    if (!admissible(v, sw, dt)) return;
    ++out.admissible;
    const double t_end = std::min(t_score, sw.t_collide);
    const Pose2 end = compose(in.pose, integrate_twist(v, t_end));
    const Projection pr = tracker_.project(position(end), s_ - 0.2, s_max);
    const double progress = (pr.s - s_) / (lim.max_speed * t_score);
    const double path_d = pr.distance / config_.path_width;
    const double heading = std::fabs(wrap_angle(end.theta - wanted_heading(pr.s, in.goal.theta, goal_gap))) / kPi;
    const double clear = std::clamp(
        (config_.preferred_clearance - sw.c_min) / (config_.preferred_clearance - config_.stop_clearance), 0.0, 1.0);
    const double collision = sw.t_collide < t_score ? 1.0 - sw.t_collide / t_score : 0.0;
    const double slow = cap > 0.0 ? (cap - speed(v)) / cap : 0.0;
    const double dyn = n_dynamic_ > 0 ? intent_dynamic_cost(v, vel, dt, cap) : 0.0;
    const double j = -config_.w_progress * progress + config_.w_path * path_d + config_.w_heading * heading +
                     config_.w_clearance * clear + config_.w_dynamic * dyn + config_.w_speed * slow +
                     config_.w_collision * collision;
    if (j < best_cost) {
      best_cost = j;
      best = v;
    }
  };
  for (int i = 0; i < nt; ++i) {
    for (double w : rots) consider({trans[i].x, trans[i].y, w});
  }
  consider({0.0, 0.0, 0.0});
  out.cmd = best;
  // Standing still away from the goal is being blocked, whatever else was admissible.
  out.status = (speed(best) < 0.01 && std::fabs(best.w) < 0.05) ? LocalStatus::blocked : LocalStatus::following;
}

}  // namespace pp::control
