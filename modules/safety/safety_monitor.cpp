// The monitor's cycle: watchdogs -> target (limits, or zero on a fault) -> acceleration limits relative
// to the last output -> the footprint sweep, which always has the last word, so neither a ramp nor a
// fallback can move the robot toward something the laser sees, has seen behind, or has never seen.
#include "safety/safety_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace pp::safety {
namespace {

using msgs::SafetyReason;
using msgs::SafetyState;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kZeroCommand = 1e-6;          // below this (m/s or rad/s) an output is exactly zero
constexpr std::size_t kMaxBlindPoints = 4096;  // remembered returns and unseen cells behind, per step
constexpr double kMemoryCell = 0.02;           // m: the memory's cells (SeenSpaceConfig, ScanMemoryConfig)

// The memory of returns: one point per 2 cm, kept while within 2 m (what can come within reach while
// the laser is turned away), for a minute unless the laser sees past it. 4096 points are 82 m of wall.
// Returns of something walking (where the laser saw through half a second before) are kept 2 s, the
// memory's default: kept for a minute, a person who walked past stood behind the robot as a wall.
sensing::ScanMemoryConfig returns_memory_config() noexcept {
  sensing::ScanMemoryConfig c;
  c.capacity = 4096;
  c.cell = kMemoryCell;
  c.radius = 2.0;
  c.max_age_s = 60.0;
  return c;
}

// The seen cells: beams mark up to 1.5 m (farther space is seen again on the way, or the body has
// been there).
SeenSpaceConfig seen_space_config() noexcept {
  SeenSpaceConfig c;
  c.cell = kMemoryCell;
  c.side = 192;  // 3.84 m: twice the ray radius and more
  c.ray_radius = 1.5;
  return c;
}

int64_t to_ns(double seconds) noexcept { return static_cast<int64_t>(std::llround(seconds * 1e9)); }
double speed_of(const Twist& t) noexcept { return std::hypot(t.vx, t.vy); }
Twist scaled(const Twist& t, double s) noexcept { return {t.vx * s, t.vy * s, t.w * s}; }
bool is_zero(const Twist& t) noexcept { return t.vx == 0.0 && t.vy == 0.0 && t.w == 0.0; }
// Translating more than kBackingAngle behind sideways: the rear edge moves into the blind side.
constexpr double kBackingAngle = 0.1;  // rad
bool backs_up(const Twist& t) noexcept { return t.vx < -std::sin(kBackingAngle) * speed_of(t); }

// Faults stop the robot; listed most important first (a blind robot matters more than a silent one).
constexpr SafetyReason kFaultPriority[] = {
    SafetyReason::scan_stale,      SafetyReason::scan_invalid,    SafetyReason::odom_jump,
    SafetyReason::odom_stale,      SafetyReason::command_invalid, SafetyReason::heartbeat_missed,
    SafetyReason::deadline_misses, SafetyReason::command_stale,
};
constexpr uint32_t fault_mask() noexcept {
  uint32_t m = 0;
  for (SafetyReason r : kFaultPriority) m |= reason_bit(r);
  return m;
}
constexpr uint32_t kFaultMask = fault_mask();

}  // namespace

double start_turning_radius(const SafetyParams& p) noexcept {
  return circumradius(p.footprint) + p.min_clearance + p.memory_margin;
}

SafetyMonitor::SafetyMonitor(const SafetyParams& params)
    : params_(params),
      seen_returns_(returns_memory_config()),
      seen_space_(seen_space_config()),
      scan_points_(msgs::LaserScan::kMaxBeams),
      memory_points_(kMaxBlindPoints),
      scratch_points_(msgs::LaserScan::kMaxBeams + kMaxBlindPoints),
      scratch_thresholds_(msgs::LaserScan::kMaxBeams + kMaxBlindPoints) {
  watched_count_ = std::min(params_.watched_threads.size(), kMaxWatched);
  for (std::size_t i = 0; i < watched_count_; ++i)
    msgs::copy_text(watched_[i].name, params_.watched_threads[i].c_str());
}

bool SafetyMonitor::fresh(int64_t stamp_ns, int64_t now_ns, double max_age) const noexcept {
  // A stamp far in the future is as untrustworthy as an old one.
  const int64_t limit = to_ns(max_age);
  return now_ns - stamp_ns <= limit && stamp_ns - now_ns <= limit;
}

void SafetyMonitor::on_scan(const msgs::LaserScan& scan) noexcept {
  // The same sample delivered again (a node polling a latest-value topic) is not a new scan.
  if (have_scan_ && scan.header.stamp_ns == scan_stamp_ns_ && scan.header.seq == scan_seq_) return;
  have_scan_ = true;
  scan_stamp_ns_ = scan.header.stamp_ns;
  scan_seq_ = scan.header.seq;
  const uint32_t repeats = frozen_.update(scan);
  scan_frozen_ = repeats > params_.frozen_scan_limit;
  ScanPoints& next = points_[1 - active_points_];
  const ScanSummary summary = next.convert(scan, params_.footprint, params_.self_hit_depth);
  // "No return" (0 or beyond range_max) is a legitimate reading of open space; NaN/inf is not.
  // A laser that sees nothing at all is treated as broken: indoors something is always in range.
  scan_valid_ = summary.well_formed &&
                static_cast<double>(summary.finite) >= params_.min_valid_fraction * summary.beams &&
                summary.valid >= params_.min_returns;
  // A repeat carries old data under a new stamp: keep the original (older) points, so the sweep
  // accounts for their true age until the frozen-scan watchdog stops the robot.
  if (scan_valid_ && repeats == 0) {
    active_points_ = 1 - active_points_;
    have_points_ = true;
    pending_scan_ = scan;
    scan_pending_ = true;
    const double last = scan.angle_min + (summary.beams - 1.0) * scan.angle_increment;
    blind_bearing_ = std::min(std::fabs(scan.angle_min), std::fabs(last));
  }
}

void SafetyMonitor::on_odometry(const msgs::Odometry& odometry) noexcept {
  const Pose2 pose{odometry.x, odometry.y, odometry.theta};
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta)) {
    odometry_jump_pending_ = true;  // broken odometry: treated as a jump, and it goes stale
    return;
  }
  const int64_t stamp = odometry.header.stamp_ns;
  if (have_odometry_) {
    if (stamp <= odometry_stamp_ns_) return;
    const OdometryJumpLimits limits{params_.odom_jump_speed, params_.odom_jump_distance, params_.odom_jump_turn_rate,
                                    params_.odom_jump_angle};
    if (is_odometry_jump(odometry_pose_, odometry_stamp_ns_, pose, stamp, limits)) {
      odometry_jump_pending_ = true;
      odometry_.clear();  // poses across the jump cannot be compared
      // The body did not jump: the memory stays where the world is, so the robot keeps its place in it
      // (wrong by at most its motion in one odometry period).
      memory_from_odometry_ = compose(memory_from_odometry_, compose(odometry_pose_, inverse(pose)));
      scan_pending_ = false;
    }
  }
  odometry_.push(stamp, pose);
  odometry_pose_ = pose;
  odometry_stamp_ns_ = stamp;
  have_odometry_ = true;
}

void SafetyMonitor::on_request(const msgs::BaseCommand& request) noexcept {
  have_request_ = true;  // the latest arrival wins: one bad stamp must not lock out the ones after it
  request_ = request;
  const bool finite = std::isfinite(request.vx) && std::isfinite(request.vy) && std::isfinite(request.w);
  request_valid_ = finite && std::hypot(request.vx, request.vy) <= params_.absurd_factor * params_.max_speed &&
                   std::fabs(request.w) <= params_.absurd_factor * params_.max_turn;
}

void SafetyMonitor::on_obstacles(const msgs::Obstacles& obstacles) noexcept {
  have_obstacles_ = true;
  obstacles_stamp_ns_ = obstacles.header.stamp_ns;
  bool near = false;
  const uint32_t count = std::min(obstacles.count, msgs::Obstacles::kMaxObstacles);
  for (uint32_t i = 0; i < count; ++i) {
    const msgs::Obstacle& o = obstacles.items[i];
    if (o.dynamic && !(o.distance >= params_.dynamic_radius)) near = true;  // NaN distance counts as near
  }
  dynamic_near_ = near;
}

void SafetyMonitor::on_health(const msgs::ThreadHealth& health) noexcept {
  for (std::size_t i = 0; i < watched_count_; ++i) {
    Watched& w = watched_[i];
    if (std::strncmp(w.name, health.name, kThreadNameSize) != 0) continue;
    if (!w.seen || health.cycles != w.cycles) w.progress_stamp_ns = health.header.stamp_ns;
    w.seen = true;
    w.cycles = health.cycles;
    w.stamp_ns = health.header.stamp_ns;
    w.misses.update(health.header.stamp_ns, health.deadline_misses);
    return;
  }
}

uint32_t SafetyMonitor::evaluate_faults(int64_t now) noexcept {
  std::array<bool, kReasons> cond{};
  auto set = [&cond](SafetyReason r, bool v) { cond[static_cast<std::size_t>(r)] = v; };
  set(SafetyReason::scan_stale, !have_scan_ || !fresh(scan_stamp_ns_, now, params_.scan_max_age));
  set(SafetyReason::scan_invalid, have_scan_ && (!scan_valid_ || scan_frozen_));
  set(SafetyReason::odom_stale, !have_odometry_ || !fresh(odometry_stamp_ns_, now, params_.odom_max_age));
  set(SafetyReason::odom_jump, odometry_jump_pending_);
  odometry_jump_pending_ = false;
  set(SafetyReason::command_stale, !have_request_ || !fresh(request_.header.stamp_ns, now, params_.command_max_age));
  set(SafetyReason::command_invalid, have_request_ && !request_valid_);
  bool missed = false, misses = false;
  const int64_t window = to_ns(params_.deadline_window);
  for (std::size_t i = 0; i < watched_count_; ++i) {
    const Watched& w = watched_[i];
    if (!w.seen || !fresh(w.stamp_ns, now, params_.heartbeat_max_age) ||
        !fresh(w.progress_stamp_ns, now, params_.heartbeat_max_age)) {
      missed = true;
    }
    if (w.misses.misses_within(now, window) > params_.max_deadline_misses) misses = true;
  }
  set(SafetyReason::heartbeat_missed, missed);
  set(SafetyReason::deadline_misses, misses);

  const int64_t hold = to_ns(params_.recovery_hold);
  uint32_t active = 0;
  for (SafetyReason r : kFaultPriority) {
    const auto i = static_cast<std::size_t>(r);
    if (cond[i]) {
      last_true_ns_[i] = now;
      ever_true_[i] = true;
      latched_ |= params_.latching_faults & reason_bit(r);
    }
    if (cond[i] || (ever_true_[i] && now - last_true_ns_[i] < hold) || (latched_ & reason_bit(r))) {
      active |= reason_bit(r);
    }
  }
  return active;
}

Twist SafetyMonitor::limit_request(const Twist& request, int64_t now, RequestScales& k) const noexcept {
  // Every limit is a scale factor of the same command, so they compare like with like, and applying
  // the smallest keeps the path's curvature.
  const double speed = speed_of(request);
  const double turn = std::fabs(request.w);
  k = RequestScales{};
  if (speed > params_.max_speed) k.speed = params_.max_speed / speed;
  if (turn > params_.max_turn) k.speed = std::min(k.speed, params_.max_turn / turn);
  const bool assume_near = !have_obstacles_ || !fresh(obstacles_stamp_ns_, now, params_.obstacles_max_age);
  if ((dynamic_near_ || assume_near) && speed > params_.dynamic_speed) k.dynamic = params_.dynamic_speed / speed;
  // The laser sees +-2 rad only: backwards the robot is blind, so it backs up slowly.
  if (-request.vx > params_.max_unseen_speed) k.unseen = params_.max_unseen_speed / -request.vx;
  return scaled(request, std::min({k.speed, k.dynamic, k.unseen}));
}

Twist SafetyMonitor::limit_acceleration(const Twist& target, double dt, bool fault, uint32_t& limits) const noexcept {
  const Twist& last = last_output_;
  const double dvx = target.vx - last.vx, dvy = target.vy - last.vy, dw = target.w - last.w;
  // Braking (a change against the current motion) may use the higher deceleration.
  const double brake = fault ? params_.fault_brake : params_.max_brake;
  const double angular_brake = fault ? params_.fault_angular_brake : params_.max_angular_brake;
  const double a_v = dvx * last.vx + dvy * last.vy < 0.0 ? brake : params_.max_accel;
  const double a_w = dw * last.w < 0.0 ? angular_brake : params_.max_angular_accel;
  const double needed = std::max(std::hypot(dvx, dvy) / a_v, std::fabs(dw) / a_w);
  if (needed <= dt) return target;
  limits |= reason_bit(SafetyReason::accel_limit);
  // Straight towards the target in twist space: a pure slow-down stays a scaled copy of the last
  // output, so the robot brakes along the path the sweep checked.
  const double f = dt / needed;
  return {last.vx + f * dvx, last.vy + f * dvy, last.w + f * dw};
}

SafeScale SafetyMonitor::sweep(const Twist& command, const Pose2& start, const StopModel& stop) noexcept {
  if (blind_overflow_) return {0.0, 0.0};
  const SweepScratch scratch{scratch_points_.data(), scratch_thresholds_.data(), scratch_points_.size()};
  SafeScale seen = largest_safe_scale(params_.footprint, start, command, stop, params_.min_clearance,
                                      scan_points_.data(), scan_count_, params_.sweep_resolution, scratch);
  // Never-seen space counts only for backing up: turning and sliding sideways sweep the blind strip
  // behind the rear edge only within the margins (see backs_up).
  const std::size_t n = backs_up(command) ? memory_count_ : returns_count_;
  if (n == 0 || seen.scale <= 0.0) return seen;
  const SafeScale remembered =
      largest_safe_scale(params_.footprint, start, command, stop, params_.min_clearance + params_.memory_margin,
                         memory_points_.data(), n, params_.sweep_resolution, scratch);
  seen.scale = std::min(seen.scale, remembered.scale);
  return seen;
}

void SafetyMonitor::remember() noexcept {
  if (!scan_pending_ || odometry_.empty()) return;
  Pose2 at_scan;
  const int64_t stamp = pending_scan_.header.stamp_ns;
  if (!odometry_.pose_at(stamp, at_scan)) {
    // Odometry not yet at the scan's time: wait for it; older than the history: too late to place.
    if (stamp < odometry_.latest_stamp()) scan_pending_ = false;
    return;
  }
  scan_pending_ = false;
  const Pose2 laser = compose(memory_from_odometry_, at_scan);
  seen_returns_.update(laser, pending_scan_, stamp * 1e-9);
  seen_space_.mark_scan(laser, pending_scan_);
}

void SafetyMonitor::gather_obstacles(const Pose2& start, double reach) noexcept {
  const ScanPoints& pts = points_[active_points_];
  scan_count_ = std::min(pts.size(), scan_points_.size());
  std::copy(pts.data(), pts.data() + scan_count_, scan_points_.begin());
  memory_count_ = 0;
  returns_count_ = 0;
  blind_overflow_ = false;
  if (!have_odometry_ || odometry_.empty()) return;
  // The robot now, in the memory frame; the memory's points come out in its frame and go to the scan's.
  const Pose2 robot = compose(memory_from_odometry_, odometry_.latest_pose());
  seen_space_.mark_footprint(params_.footprint, robot);
  const sensing::BlindSector sector{reach, blind_bearing_, 0.01};
  const auto room = static_cast<uint32_t>(memory_points_.size());
  uint32_t n = 0;
  seen_returns_.append_blind(robot, sector, memory_points_.data(), &n, room);
  uint32_t kept = 0;
  for (uint32_t i = 0; i < n; ++i) {
    // A remembered return inside the body is stale (the robot stands there): it must not trap it.
    if (signed_distance(params_.footprint, memory_points_[i]) > 0.0) memory_points_[kept++] = memory_points_[i];
  }
  n = kept;
  returns_count_ = n;
  seen_space_.append_unseen(robot, reach, blind_bearing_, memory_points_.data(), &n, room);
  // A full buffer may have left something out; better no motion than a guess.
  blind_overflow_ = n >= room;
  for (uint32_t i = 0; i < n; ++i) memory_points_[i] = transform(start, memory_points_[i]);
  memory_count_ = n;
}

Twist SafetyMonitor::limit_clearance(const Twist& command, int64_t now, uint32_t& limits, double& clearance) noexcept {
  clearance = kInf;
  if (!have_points_) {
    // Never seen anything: no sight, no motion.
    if (!is_zero(command)) limits |= reason_bit(SafetyReason::clearance);
    return {};
  }
  const ScanPoints& pts = points_[active_points_];
  // Where the robot is now relative to where the scan was taken, and how long it may have moved unseen.
  Pose2 start{};
  double unseen = (now - pts.stamp_ns()) * 1e-9;
  // The last good scan justifies a fault's stop ramp, which is over by then; older sight justifies nothing.
  if (unseen > params_.max_sight_age) {
    if (!is_zero(command)) limits |= reason_bit(SafetyReason::clearance);
    return {};
  }
  Pose2 at_scan;
  if (params_.compensate_motion && have_odometry_ && fresh(odometry_stamp_ns_, now, params_.odom_max_age) &&
      odometry_.pose_at(pts.stamp_ns(), at_scan)) {
    start = compose(inverse(at_scan), odometry_.latest_pose());
    unseen = (now - odometry_.latest_stamp()) * 1e-9;
  }
  const StopModel stop{std::max(unseen, 0.0) + params_.cycle_period + params_.actuation_delay, params_.max_brake,
                       params_.max_angular_brake};
  // Everything the footprint can reach before it stops at full speed, plus the margins.
  const double v = params_.max_speed;
  const double reach = circumradius(params_.footprint) + v * stop.reaction_time + v * v / (2.0 * stop.brake_decel) +
                       params_.min_clearance + params_.memory_margin + params_.sweep_resolution;
  gather_obstacles(start, reach);
  SafeScale result = sweep(command, start, stop);
  clearance = result.clearance;
  double s = result.scale < params_.min_scale ? 0.0 : result.scale;
  if (s >= 1.0) return command;
  limits |= reason_bit(SafetyReason::clearance);
  Twist out = scaled(command, s);
  const bool translates = command.vx != 0.0 || command.vy != 0.0;
  if (s == 0.0 && params_.rotate_when_blocked && translates && command.w != 0.0) {
    // The path is blocked; turning on the spot (or sliding without turning) may still be safe.
    const Twist parts[2] = {{0.0, 0.0, command.w}, {command.vx, command.vy, 0.0}};
    double best = 0.0;
    for (const Twist& part : parts) {
      const double ps = sweep(part, start, stop).scale;
      if (ps < params_.min_scale) continue;
      const double progress = ps * std::max(speed_of(part) / params_.max_speed, std::fabs(part.w) / params_.max_turn);
      if (progress > best) {
        best = progress;
        out = scaled(part, ps);
      }
    }
  }
  return out;
}

msgs::BaseCommand SafetyMonitor::step(int64_t now, msgs::SafetyStatus& status) noexcept {
  double dt = params_.cycle_period;
  if (have_step_) dt = std::clamp((now - last_step_ns_) * 1e-9, 0.0, 2.0 * params_.cycle_period);
  last_step_ns_ = now;
  have_step_ = true;

  const uint32_t faults = evaluate_faults(now);
  const bool stop = (faults & kFaultMask) != 0;
  remember();  // the memory takes the newest scan before the decision
  Twist request{};
  if (have_request_ && request_valid_) request = {request_.vx, request_.vy, request_.w};

  RequestScales k;
  const Twist target = stop ? Twist{} : limit_request(request, now, k);
  uint32_t limits = 0;
  if (k.speed < 1.0) limits |= reason_bit(SafetyReason::speed_limit);
  if (k.dynamic < 1.0) limits |= reason_bit(SafetyReason::dynamic_near);
  const Twist ramped = limit_acceleration(target, dt, stop, limits);
  double clearance = kInf;
  uint32_t swept = 0;
  Twist out = limit_clearance(ramped, now, swept, clearance);
  if (k.unseen < 1.0) swept |= reason_bit(SafetyReason::clearance);
  limits |= swept;
  if (speed_of(out) < kZeroCommand && std::fabs(out.w) < kZeroCommand) out = {};
  last_output_ = out;

  msgs::BaseCommand command;
  command.header.stamp_ns = now;
  command.header.seq = ++command_seq_;
  command.vx = out.vx;
  command.vy = out.vy;
  command.w = out.w;
  command.source = stop || !have_request_ ? msgs::CommandSource::safety : request_.source;

  status = msgs::SafetyStatus{};
  status.header.stamp_ns = now;
  status.header.seq = ++status_seq_;
  status.vx = out.vx;
  status.vy = out.vy;
  status.w = out.w;
  status.min_clearance = clearance;
  status.active_faults = faults | limits;
  const bool moving = !is_zero(out);
  if (stop) {
    status.state = moving ? SafetyState::stopping : SafetyState::stopped;
    for (SafetyReason r : kFaultPriority) {
      if (faults & reason_bit(r)) {
        status.reason = r;
        break;
      }
    }
    status.scale = 0.0;
    return command;
  }
  // The sweep has the last word; otherwise the smallest of the request's scale factors binds
  // (ties go to the more important reason); acceleration limits only delay the request.
  if (swept) {
    status.reason = SafetyReason::clearance;
  } else if (k.dynamic < 1.0 || k.speed < 1.0) {
    status.reason = k.dynamic <= k.speed ? SafetyReason::dynamic_near : SafetyReason::speed_limit;
  } else if (limits & reason_bit(SafetyReason::accel_limit)) {
    status.reason = SafetyReason::accel_limit;
  }
  const auto norm = [this](const Twist& t) {
    return std::max(speed_of(t) / params_.max_speed, std::fabs(t.w) / params_.max_turn);
  };
  const double requested = norm(request);
  status.scale = requested > 0.0 ? std::min(1.0, norm(out) / requested) : 1.0;
  if (!is_zero(request) && !moving) {
    status.state = SafetyState::stopped;
  } else {
    status.state = status.reason == SafetyReason::none ? SafetyState::ok : SafetyState::limiting;
  }
  return command;
}

}  // namespace pp::safety
