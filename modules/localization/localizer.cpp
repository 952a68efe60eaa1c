// The localizer's update logic: when to run the filter, which pose to refine, and the
// convergence / loss judgement. See localizer.hpp.
#include "localization/localizer.hpp"

#include <algorithm>
#include <cmath>

namespace pp::localization {

namespace {
// Odometry deltas larger than this in one sample are jumps (0.5 m/s, 1.2 rad/s at 30 Hz would
// be 1.7 cm and 0.04 rad; the margins allow dropped samples).
constexpr double kMaxOdomStep = 0.5;  // m
constexpr double kMaxOdomTurn = 1.0;  // rad
constexpr double kGolden = 0.6180339887498949;

bool finite_pose(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

// Picks `want` of the `n` points evenly, starting at a fractional phase.
int subsample(const double* x, const double* y, int n, int want, double phase, double* ox, double* oy) noexcept {
  if (want >= n) {
    std::copy(x, x + n, ox);
    std::copy(y, y + n, oy);
    return n;
  }
  const double stride = static_cast<double>(n) / want;
  for (int k = 0; k < want; ++k) {
    const int i = std::min(n - 1, static_cast<int>((k + phase) * stride));
    ox[k] = x[i];
    oy[k] = y[i];
  }
  return want;
}
}  // namespace

Localizer::Localizer(const map::Map& map, const LocalizationParams& params)
    : params_(params),
      field_(map::static_segments(map), all_door_segments(map), map.bounds, map.start_area, params_),
      filter_(field_, params_, map.start_area),
      refiner_(field_, params_),
      check_(field_, params_),
      rng_(params.seed) {
  filter_.init_start_area(rng_);
  filter_stats_ = filter_.stats();
  pose_ = filter_stats_.mode;
  publish_from_filter();
}

void Localizer::on_odometry(const msgs::Odometry& odom) noexcept {
  ++stats_.odometry_samples;
  const Pose2 cur{odom.x, odom.y, odom.theta};
  if (!finite_pose(cur)) {
    ++stats_.odometry_jumps;
    return;
  }
  const auto record = [&](const Pose2& pose) {
    odom_head_ = (odom_head_ + 1) % kOdomHistory;
    odom_history_[odom_head_] = {odom.header.stamp_ns, pose};
    odom_count_ = std::min(odom_count_ + 1, kOdomHistory);
  };
  if (!have_odom_) {
    have_odom_ = true;
    last_odom_ = cur;
    odom_at_filter_ = cur;
    record(cur);
    return;
  }
  if (odom_count_ > 0 && odom.header.stamp_ns != 0 && odom.header.stamp_ns < odom_history_[odom_head_].stamp_ns) {
    // Time went backwards: the history no longer orders; start it again from here.
    odom_count_ = 0;
  }
  const Pose2 d = compose(inverse(last_odom_), cur);
  if (std::hypot(d.x, d.y) > kMaxOdomStep || std::fabs(d.theta) > kMaxOdomTurn) {
    // Re-anchor without integrating: keep the motion the filter has not seen yet.
    ++stats_.odometry_jumps;
    const Pose2 pending = compose(inverse(odom_at_filter_), last_odom_);
    last_odom_ = cur;
    odom_at_filter_ = compose(cur, inverse(pending));
    odom_count_ = 0;  // the records before the jump are in another frame
    record(cur);
    // The global check's candidates are corrections of the old odometry frame.
    check_.reset();
    drop_challenger();
    pending_count_ = 0;
    return;
  }
  last_odom_ = cur;
  record(cur);
  pose_ = compose(pose_, d);
  estimate_.pose = pose_;
}

Pose2 Localizer::odom_at(int64_t stamp) const noexcept {
  if (odom_count_ == 0 || stamp == 0) return last_odom_;
  const OdomRecord& newest = odom_history_[odom_head_];
  if (newest.stamp_ns == 0 || stamp >= newest.stamp_ns) return last_odom_;
  // Walk back to the first record at or before stamp.
  for (int k = 1; k < odom_count_; ++k) {
    const OdomRecord& older = odom_history_[(odom_head_ - k + kOdomHistory) % kOdomHistory];
    const OdomRecord& newer = odom_history_[(odom_head_ - k + 1 + kOdomHistory) % kOdomHistory];
    if (older.stamp_ns <= stamp) {
      const double span = static_cast<double>(newer.stamp_ns - older.stamp_ns);
      const double f = span > 0.0 ? static_cast<double>(stamp - older.stamp_ns) / span : 1.0;
      const Pose2 d = compose(inverse(older.pose), newer.pose);
      return compose(older.pose, {f * d.x, f * d.y, f * d.theta});
    }
  }
  return odom_history_[(odom_head_ - odom_count_ + 1 + kOdomHistory) % kOdomHistory].pose;
}

int Localizer::prepare_beams(const msgs::LaserScan& scan) noexcept {
  const uint32_t count = scan.count;
  if (count == 0 || count > msgs::LaserScan::kMaxBeams || !std::isfinite(scan.angle_min) ||
      !std::isfinite(scan.angle_increment))
    return 0;
  if (count != cached_count_ || scan.angle_min != cached_angle_min_ || scan.angle_increment != cached_increment_) {
    for (uint32_t i = 0; i < count; ++i) {
      const double a = scan.angle_min + i * scan.angle_increment;
      beam_cos_[i] = std::cos(a);
      beam_sin_[i] = std::sin(a);
    }
    cached_count_ = count;
    cached_angle_min_ = scan.angle_min;
    cached_increment_ = scan.angle_increment;
  }
  const double rmin = std::max(static_cast<double>(scan.range_min), 1e-3);
  const double rmax = static_cast<double>(scan.range_max);
  const Pose2& off = params_.laser_offset;
  far_beams_ = 0;
  const double oc = std::cos(off.theta), os = std::sin(off.theta);
  int n = 0;
  for (uint32_t i = 0; i < count; ++i) {
    const double r = scan.ranges[i];
    // No return (below range_min, at or above range_max, NaN, inf): skipped, never an obstacle.
    if (!(r >= rmin && r < rmax)) continue;
    if (r > params_.far_range) ++far_beams_;
    const double lx = r * beam_cos_[i], ly = r * beam_sin_[i];
    bx_[n] = off.x + oc * lx - os * ly;
    by_[n] = off.y + os * lx + oc * ly;
    ++n;
  }
  return n;
}

// Long on purpose: one scan's update in the order it must happen (beams, the filter update, the
// refinement from the track or the mode, convergence, loss, the global check, the estimate); the
// stages share the scan's instant and poses, which a split would pass through every call.
// NOLINTNEXTLINE(readability-function-size)
void Localizer::on_scan(const msgs::LaserScan& scan) noexcept {
  ++stats_.scans;
  filter_evaluations_ = 0;
  const int n = prepare_beams(scan);
  if (n < params_.min_valid_beams) {
    ++stats_.scans_rejected;
    return;
  }

  // Everything below is at the scan's instant: odometry there, and the tracked pose there.
  const Pose2 odom_scan = odom_at(scan.header.stamp_ns);
  const Pose2 scan_to_now = compose(inverse(odom_scan), last_odom_);
  const Pose2 tracked = compose(pose_, inverse(scan_to_now));

  // Filter update: every scan until converged, then after enough motion.
  const Pose2 delta = compose(inverse(odom_at_filter_), odom_scan);
  const bool moved = std::hypot(delta.x, delta.y) > params_.update_min_translation ||
                     std::fabs(delta.theta) > params_.update_min_rotation;
  if (!converged_ || moved) {
    filter_.predict(delta, !converged_, rng_);
    odom_at_filter_ = odom_scan;
    const int budget = params_.max_beam_evaluations / std::max(1, filter_.size());
    const int want = std::min(n, std::clamp(budget, params_.min_filter_beams, params_.filter_beams));
    beam_phase_ = (beam_phase_ + 1) % 1000003u;
    const double phase = std::fmod(beam_phase_ * kGolden, 1.0);
    const int nb = subsample(bx_, by_, n, want, phase, fx_, fy_);
    filter_evaluations_ = filter_.size() * nb;
    const double sigma =
        std::clamp(params_.sigma_spread_gain * filter_stats_.spread_xy, params_.sigma_hit_min, params_.sigma_hit_max);
    const double w_avg = filter_.weigh(fx_, fy_, nb, sigma);
    filter_.compute_stats();
    filter_stats_ = filter_.stats();  // before resampling: the mode needs the weights
    if (w_slow_ <= 0.0) {
      w_slow_ = w_fast_ = w_avg;
    } else {
      w_slow_ += params_.alpha_slow * (w_avg - w_slow_);
      w_fast_ += params_.alpha_fast * (w_avg - w_fast_);
    }
    // Random particles (augmented MCL's recovery) only while no track is held. A tracked filter
    // that takes them in is one injected particle away from a wrong mode: on an alias that
    // explains a scan half hidden by a passer-by better than the truth does (the hospital's
    // half-turn twin, beams through walls and all), it outweighs every particle of the true cloud
    // on one scan, and the mode and spread go with it. Replacing a track is the global check's
    // job, with a margin, a run of scans and no beam through a wall; a lost track gets the
    // global search.
    const double inject = tracking_ ? 0.0 : std::clamp(1.0 - w_fast_ / w_slow_, 0.0, params_.max_injection);
    if (filter_.resample_if_needed(inject, rng_)) {
      ++stats_.resamplings;
      stats_.last_injection = inject;
    }
    ++stats_.filter_updates;
  }

  // The filter's mode at the scan's instant (it was computed at the last filter update).
  const Pose2 mode = compose(filter_stats_.mode, compose(inverse(odom_at_filter_), odom_scan));

  // Refinement, from the tracked pose when there is one, and from the filter's mode when not
  // tracking or when the two disagree; the better agreement wins (the track needs a clear loss).
  const int rn = subsample(bx_, by_, n, std::min(n, params_.refine_beams), 0.5, rx_, ry_);
  const auto far_from = [&](const Pose2& a, const Pose2& b) {
    return std::hypot(a.x - b.x, a.y - b.y) > params_.consistency_xy ||
           std::fabs(wrap_angle(a.theta - b.theta)) > params_.consistency_theta;
  };
  RefineResult r;
  bool have = false;
  if (tracking_) {
    r = refiner_.refine(tracked, rx_, ry_, rn);
    have = true;
  }
  if (!tracking_ || far_from(mode, tracked)) {
    const RefineResult rm = refiner_.refine(mode, rx_, ry_, rn);
    if (!have || (rm.ok && (!r.ok || rm.agreement > r.agreement + 0.1))) r = rm;
    have = true;
  }
  Pose2 at_scan = tracked;
  if (r.ok) {
    ++stats_.refinements_ok;
    at_scan = r.pose;
  } else if (!tracking_) {
    at_scan = mode;
  }
  pose_ = compose(at_scan, scan_to_now);
  match_ = r.agreement;
  const double through = see_through(at_scan, n);
  stats_.last_see_through = through;

  // Convergence: a tight cloud, agreement with the map (and no beam through a wall), and the two
  // estimates consistent, sustained over converge_count scans.
  const ParticleStats& st = filter_stats_;
  const bool consistent = !far_from(at_scan, mode);
  const bool tight = st.spread_xy < params_.converged_spread_xy && st.spread_theta < params_.converged_spread_theta;
  if (tracking_) {
    // Loss: the flag drops after suspect_count bad scans (the pose is doubtful), the track is
    // abandoned for a global search after lost_count.
    const bool bad = !r.ok || !consistent || match_ < params_.agreement_lost || through > params_.see_through_lost;
    bad_scans_ = bad ? bad_scans_ + 1 : 0;
    if (bad_scans_ >= params_.lost_count) {
      ++stats_.lost_events;
      // The global check carries on (sweep, candidates, a challenger and its run of wins): it
      // usually finds the robot before the filter's global search does.
      start_global_search(true);
      return;
    }
    if (bad_scans_ >= params_.suspect_count && converged_) {
      converged_ = false;
      good_scans_ = 0;
    }
    if (st.spread_xy > 2.0 * params_.converged_spread_xy || st.spread_theta > 2.0 * params_.converged_spread_theta) {
      converged_ = false;
      tracking_ = false;
      good_scans_ = 0;
    }
  }
  if (!converged_) {
    // A scan that ends close round the robot (boxed in, or inside an unknown obstacle) fits
    // countless places on the map: it may keep a track but never starts one.
    const bool open = far_beams_ >= params_.far_fraction_converged * n;
    const bool good = r.ok && tight && consistent && open && match_ >= params_.agreement_converged &&
                      through <= params_.see_through_converged;
    good_scans_ = good ? good_scans_ + 1 : 0;
    if (good_scans_ >= params_.converge_count) {
      converged_ = true;
      ever_converged_ = true;
      start_prior_ = false;
      tracking_ = true;
      bad_scans_ = 0;
      stuck_scans_ = 0;
    }
  }
  if (!tracking_) {
    // A tight cloud that keeps failing the gate is taken for a wrong mode (the true pose lost its
    // particles, and only a fresh global spread can bring them back). Heavy clutter can make a
    // right cloud fail too; the restart then costs time, not correctness.
    const bool rejected = tight && (match_ < params_.agreement_converged || through > params_.see_through_converged);
    stuck_scans_ = rejected ? stuck_scans_ + 1 : 0;
    if (stuck_scans_ >= params_.stuck_count) {
      ++stats_.stuck_restarts;
      // Along a corridor the beam-end model hardly tells poses a few decimetres apart, and a cloud
      // can settle on one whose beams pass through the walls' openings: the see-through gate
      // rejects it. While the particles come from the start area the truth is next to it, and a
      // global spread would rather find one of the map's aliases; so look round the cloud first.
      // A cloud from a global spread has no such prior: near it there may be only a look-alike
      // (hospital_kidnap seed 4 at 16 s: one passed the gate, and the robot was lost 17.5 s).
      if (const auto near = start_prior_ ? search_near(at_scan, rn, n) : std::nullopt) {
        ++stats_.stuck_found_near;
        restart_around(near->pose, odom_scan, scan_to_now, near->agreement);
        return;
      }
      start_global_search(true);
      return;
    }
  }
  if (params_.global_check && ever_converged_ && check_globally(odom_scan, at_scan, through, scan_to_now, n)) return;
  publish_from_filter();
}

std::optional<RefineResult> Localizer::search_near(const Pose2& at, int rn, int n) noexcept {
  const double radius = params_.stuck_search_radius;
  if (radius <= 0.0) return std::nullopt;
  // Two rings of eight starts, at half and at the full radius: a start within about 0.1 m of the
  // truth refines onto it (the hospital's start area), so the rings reach a pose up to the
  // default 0.3 m away.
  constexpr int kDirections = 8;
  std::optional<RefineResult> best;
  for (const double ring : {0.5 * radius, radius}) {
    for (int k = 0; k < kDirections; ++k) {
      const double a = 2.0 * kPi * k / kDirections;
      const Pose2 start{at.x + ring * std::cos(a), at.y + ring * std::sin(a), at.theta};
      const RefineResult r = refiner_.refine(start, rx_, ry_, rn);
      if (!r.ok || r.agreement < params_.agreement_converged) continue;
      if (best && r.agreement <= best->agreement) continue;
      if (see_through(r.pose, n) > params_.see_through_converged) continue;
      best = r;
    }
  }
  return best;
}

void Localizer::begin_new_track(const Pose2& odom_at_init) noexcept {
  filter_stats_ = filter_.stats();
  odom_at_filter_ = odom_at_init;
  converged_ = false;
  tracking_ = false;
  good_scans_ = 0;
  bad_scans_ = 0;
  stuck_scans_ = 0;
  w_slow_ = w_fast_ = 0.0;
}

void Localizer::drop_challenger() noexcept {
  have_challenger_ = false;
  challenger_wins_ = 0;
}

void Localizer::restart_around(const Pose2& at_scan, const Pose2& odom_scan, const Pose2& scan_to_now,
                               double agreement) noexcept {
  // The usual convergence gate then decides: the new pose is not trusted blindly either.
  filter_.init_around(at_scan, 0.05, 0.03, 4 * params_.min_particles, rng_);
  begin_new_track(odom_scan);
  drop_challenger();
  check_.reset();
  pending_count_ = 0;
  pose_ = compose(at_scan, scan_to_now);
  match_ = agreement;
  publish_from_filter();
}

bool Localizer::check_globally(const Pose2& odom_scan, const Pose2& at_scan, double through, const Pose2& scan_to_now,
                               int n) noexcept {
  // The sweep pauses while the filter used more than half its beam budget on this scan (a global
  // search's first updates), so the two never add up to much more than the filter's worst case.
  if (2 * filter_evaluations_ <= params_.max_beam_evaluations && check_.step(bx_, by_, n, odom_scan)) {
    ++stats_.global_sweeps;
    pending_count_ = std::min(check_.candidate_count(), kMaxPending);
    for (int i = 0; i < pending_count_; ++i) pending_[i] = check_.candidates()[i].correction;
  }
  if (pending_count_ == 0 && !have_challenger_) return false;
  // Challenger and track are compared on the same beams, refined the same way.
  const int cn = subsample(bx_, by_, n, std::min(n, params_.global_check_refine_beams), 0.25, cx_, cy_);
  // A track that sends beams through walls is no rival, however well its beams end on walls.
  const double track = through <= params_.see_through_lost ? refiner_.agreement(at_scan, cx_, cy_, cn) : 0.0;
  const double sep = params_.global_check_separation;
  const auto near = [&](const Pose2& a, const Pose2& b) {
    return std::hypot(a.x - b.x, a.y - b.y) <= sep && std::fabs(wrap_angle(a.theta - b.theta)) <= 0.35;
  };
  RefineResult best;
  bool found = false;
  const auto consider = [&](const Pose2& start) {
    const RefineResult r = refiner_.refine(start, cx_, cy_, cn);
    // A challenger: a distinct pose that agrees with the map well, clearly better than the track,
    // and sends no beam through a wall (the negative information aliases usually violate).
    if (!r.ok || near(r.pose, at_scan) || (found && r.agreement <= best.agreement)) return;
    if (r.agreement < params_.global_check_agreement || r.agreement < track + params_.global_check_margin) return;
    if (see_through(r.pose, n) > params_.see_through_converged) return;
    best = r;
    found = true;
  };
  const Pose2 previous = compose(challenger_, odom_scan);
  if (have_challenger_) consider(previous);
  // The sweep's candidates are refined a few per scan (bounded time), following the odometry.
  for (int k = 0; k < kPendingPerScan && pending_count_ > 0; ++k)
    consider(compose(pending_[--pending_count_], odom_scan));
  if (!found) {
    drop_challenger();
    return false;
  }
  if (!have_challenger_) {
    ++stats_.global_challenges;
  } else if (!near(best.pose, previous)) {
    challenger_wins_ = 0;  // another pose took over: its run of wins starts now
  }
  have_challenger_ = true;
  challenger_ = compose(best.pose, inverse(odom_scan));
  if (++challenger_wins_ < params_.global_check_confirm) return false;
  // The challenger explained the scans clearly better for long enough: restart the filter there.
  ++stats_.global_switches;
  restart_around(best.pose, odom_scan, scan_to_now, best.agreement);
  return true;
}

void Localizer::relocalize_global() noexcept { start_global_search(false); }

void Localizer::start_global_search(bool keep_check) noexcept {
  ++stats_.global_relocalizations;
  start_prior_ = false;
  filter_.init_free_space(rng_);
  begin_new_track(last_odom_);
  match_ = 0.0;
  if (!keep_check) {
    check_.reset();
    drop_challenger();
    pending_count_ = 0;
  }
  pose_ = filter_stats_.mode;
  publish_from_filter();
}

double Localizer::see_through(const Pose2& pose, int n) const noexcept {
  const int want = std::min(n, params_.see_through_beams);
  if (want <= 0) return 0.0;
  const Vec2 laser{params_.laser_offset.x, params_.laser_offset.y};
  const Vec2 origin = transform(pose, laser);
  const double stride = static_cast<double>(n) / want;
  const double agreement_mm = params_.agreement_distance * 1000.0;
  int checked = 0, crossing = 0;
  for (int k = 0; k < want; ++k) {
    const int i = std::min(n - 1, static_cast<int>((k + 0.5) * stride));
    const Vec2 b{bx_[i], by_[i]};
    const double range = norm(b - laser);
    const double stop = range - params_.see_through_margin;
    if (stop <= 0.0) continue;
    ++checked;
    const Vec2 end = transform(pose, laser + (stop / range) * (b - laser));
    const int wall = field_.first_wall_cell(origin, end);
    if (wall < 0) continue;
    // A shallow beam along a wall grazes that wall's raster before its end: not a crossing when
    // the beam ends on the map near the same face it touched, or within two field cells of the
    // stop (a curve in a grid map is a staircase of short faces, and the beam grazes the step
    // beside the one it ends on). Ending off the map, or on another face beyond that (the far
    // side of a wall, at least a wall's thickness on), is one.
    const Vec2 tip = transform(pose, b);
    const int cell = field_.cell(tip.x, tip.y);
    const bool explained = cell >= 0 && field_.distance_mm(cell) <= agreement_mm;
    const Vec2 wall_centre = field_.cell_corner(wall) + Vec2{0.5 * field_.resolution(), 0.5 * field_.resolution()};
    const bool beside_end = norm(wall_centre - end) <= 2.0 * field_.resolution();
    if (explained && (beside_end || field_.nearest_segment(cell) == field_.nearest_segment(wall))) continue;
    // A beam through an open doorway passes a jamb's end within a cell and touches its raster:
    // it went through the wall only if the beam's neighbours a cell and a half to either side
    // do as well (a jamb's end lets one of them by; a wall in the way stops both).
    const Vec2 dir = (end - origin) * (1.0 / std::max(1e-9, norm(end - origin)));
    const Vec2 side = Vec2{-dir.y, dir.x} * (1.5 * field_.resolution());
    if (!field_.crosses_wall(origin + side, end + side) || !field_.crosses_wall(origin - side, end - side)) continue;
    ++crossing;
  }
  return checked > 0 ? static_cast<double>(crossing) / checked : 0.0;
}

void Localizer::publish_from_filter() noexcept {
  estimate_.pose = pose_;
  for (int k = 0; k < 9; ++k) estimate_.cov[k] = filter_stats_.cov[k];
  estimate_.converged = converged_;
  estimate_.spread_xy = filter_stats_.spread_xy;
  estimate_.spread_theta = filter_stats_.spread_theta;
  estimate_.match_score = match_;
  estimate_.particles = filter_.size();
}

msgs::PoseEstimate to_message(const Estimate& e, const msgs::Header& header) noexcept {
  msgs::PoseEstimate m;
  m.header = header;
  m.x = e.pose.x;
  m.y = e.pose.y;
  m.theta = e.pose.theta;
  for (int k = 0; k < 9; ++k) m.covariance[k] = e.cov[k];
  m.converged = e.converged;
  return m;
}

}  // namespace pp::localization
