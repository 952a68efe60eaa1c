// The localizer: where PICO is on the known map, from validated odometry and laser scans.
// A particle filter finds and keeps the global hypothesis; a scan-to-map refinement makes the
// published pose precise; odometry propagates it between scans, so the pose is available at the
// odometry rate. Convergence is judged from the particle spread AND the scan's agreement with
// the map, sustained over several scans; it drops when the agreement collapses (lost), which
// also starts a global re-localization. Once it has converged, a global check (global_check.hpp)
// sweeps the whole map a slice per scan and replaces a track that another pose explains clearly
// better: a confidently wrong pose (a kidnapping in a self-similar hallway) is caught too. A scan
// that ends close round the robot (boxed in) never starts a track: it fits countless places.
//
// Call pattern (one thread, the localization node): on_odometry() for each odometry sample,
// on_scan() for each validated scan, estimate() any time. The scan is placed in time by its
// header stamp against the odometry stamps of the last second (interpolated), so odometry may
// run ahead of the scan; with stamps of 0 the latest odometry is taken as the scan's instant.
// Nothing here allocates after construction, throws, or reads a clock.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "core/geometry.hpp"
#include "localization/global_check.hpp"
#include "localization/likelihood_field.hpp"
#include "localization/localization_params.hpp"
#include "localization/particle_filter.hpp"
#include "localization/rng.hpp"
#include "localization/scan_refiner.hpp"
#include "map/map.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/odometry.hpp"
#include "msgs/pose_estimate.hpp"

namespace pp::localization {

struct Estimate {
  Pose2 pose;          // map frame
  double cov[9] = {};  // row-major over (x, y, theta): the particle cloud's covariance
  bool converged = false;
  double spread_xy = 0.0;     // m, weighted std of particle positions
  double spread_theta = 0.0;  // rad, circular std of particle headings
  double match_score = 0.0;   // fraction of valid beams within agreement_distance of the map
  int particles = 0;
};

// Counters for diagnostics and tests (monotonic since construction).
struct LocalizerStats {
  uint64_t odometry_samples = 0;
  uint64_t odometry_jumps = 0;  // deltas no base can make in one period: not integrated
  uint64_t scans = 0;
  uint64_t scans_rejected = 0;  // too few valid beams
  uint64_t filter_updates = 0;
  uint64_t resamplings = 0;
  uint64_t refinements_ok = 0;
  uint64_t lost_events = 0;  // converged track lost (agreement collapsed)
  uint64_t global_relocalizations = 0;
  uint64_t stuck_restarts = 0;     // tight cloud the scan kept rejecting: restarted (near it, else globally)
  uint64_t stuck_found_near = 0;   // of those, a pose round the cloud passed the gate: restarted there
  uint64_t global_sweeps = 0;      // global check sweeps completed
  uint64_t global_challenges = 0;  // a distinct pose beat the track by the margin (first scan of a run of wins)
  uint64_t global_switches = 0;    // ... on global_check_confirm scans in a row: the filter restarted there
  double last_injection = 0.0;     // fraction injected at the last resampling
  double last_see_through = 0.0;   // fraction of checked beams ending off the map beyond a static wall
};

class Localizer {
 public:
  // Builds the likelihood field from the map (static segments and doors) and spreads the
  // particles over the start area (over the free space if the map has none). params are
  // within the ranges the configuration reader declares.
  Localizer(const map::Map& map, const LocalizationParams& params);

  void on_odometry(const msgs::Odometry& odom) noexcept;
  void on_scan(const msgs::LaserScan& scan) noexcept;
  Estimate estimate() const noexcept { return estimate_; }
  // Forgets the pose: particles uniform over the whole free map, not converged.
  void relocalize_global() noexcept;

  const LocalizerStats& stats() const noexcept { return stats_; }
  const LikelihoodField& field() const noexcept { return field_; }
  const ParticleFilter& filter() const noexcept { return filter_; }
  const GlobalCheck& global_check() const noexcept { return check_; }

 private:
  int prepare_beams(const msgs::LaserScan& scan) noexcept;
  // The odometry pose at a stamp: interpolated between the recorded samples, clamped to the
  // oldest/newest; the latest when stamp or the records carry no time.
  Pose2 odom_at(int64_t stamp_ns) const noexcept;
  void publish_from_filter() noexcept;
  double see_through(const Pose2& pose, int n) const noexcept;
  // A stuck start-area cloud's neighbourhood: the refined pose, started from a ring of offsets round `at`
  // (stuck_search_radius), that best agrees with the scan and passes the convergence gate's
  // agreement and see-through; nullopt when none does. rn refinement beams, n valid beams.
  std::optional<RefineResult> search_near(const Pose2& at, int rn, int n) noexcept;
  // One scan of the global check; true when it replaced the track (the filter restarted around
  // the winner, pose_ set from it).
  // through: the track's see-through fraction.
  bool check_globally(const Pose2& odom_scan, const Pose2& at_scan, double through, const Pose2& scan_to_now,
                      int n) noexcept;
  // Restarts the filter around at_scan (map pose at the scan's instant), not converged.
  void restart_around(const Pose2& at_scan, const Pose2& odom_scan, const Pose2& scan_to_now,
                      double agreement) noexcept;
  // After the filter was re-initialised (odom_at_init: the odometry it starts from): no track,
  // convergence judged afresh, recovery averages reset.
  void begin_new_track(const Pose2& odom_at_init) noexcept;
  void drop_challenger() noexcept;
  // relocalize_global(); keep_check: the global check's sweep, candidates and challenger survive.
  void start_global_search(bool keep_check) noexcept;

  LocalizationParams params_;
  LikelihoodField field_;
  ParticleFilter filter_;
  ScanRefiner refiner_;
  GlobalCheck check_;
  Rng rng_;

  // Beam geometry cache (recomputed when the scan's metadata changes).
  double cached_angle_min_ = 0.0, cached_increment_ = 0.0;
  uint32_t cached_count_ = 0;
  double beam_cos_[msgs::LaserScan::kMaxBeams] = {};
  double beam_sin_[msgs::LaserScan::kMaxBeams] = {};
  // Valid beam end points of the current scan in the robot frame, and subsets of them.
  double bx_[msgs::LaserScan::kMaxBeams] = {}, by_[msgs::LaserScan::kMaxBeams] = {};
  double fx_[msgs::LaserScan::kMaxBeams] = {}, fy_[msgs::LaserScan::kMaxBeams] = {};
  double rx_[msgs::LaserScan::kMaxBeams] = {}, ry_[msgs::LaserScan::kMaxBeams] = {};
  double cx_[msgs::LaserScan::kMaxBeams] = {}, cy_[msgs::LaserScan::kMaxBeams] = {};  // global check's beams
  uint32_t beam_phase_ = 0;
  int filter_evaluations_ = 0;  // particles x beams of this scan's filter update (0: none)
  int far_beams_ = 0;           // valid beams of the current scan longer than far_range

  struct OdomRecord {
    int64_t stamp_ns = 0;
    Pose2 pose;
  };
  static constexpr int kOdomHistory = 32;  // about a second at 30 Hz
  OdomRecord odom_history_[kOdomHistory] = {};
  int odom_count_ = 0;  // valid records, newest at odom_head_
  int odom_head_ = -1;

  bool have_odom_ = false;
  Pose2 last_odom_{};       // odom frame, the newest sample
  Pose2 odom_at_filter_{};  // odom frame, at the last filter update
  Pose2 pose_{};            // published pose, map frame, at last_odom_
  bool tracking_ = false;   // pose_ comes from a converged track
  bool converged_ = false;
  bool ever_converged_ = false;  // the global check runs from the first convergence on
  // Until the first convergence, while the particles come from the start area (no global spread
  // since): the robot is known to be near them, so a stuck cloud may look round itself.
  bool start_prior_ = true;
  bool have_challenger_ = false;
  Pose2 challenger_{};  // correction of odometry (map pose = challenger_ o odometry)
  int challenger_wins_ = 0;
  static constexpr int kMaxPending = 64;     // global_check_candidates at most
  static constexpr int kPendingPerScan = 2;  // sweep candidates refined per scan
  Pose2 pending_[kMaxPending] = {};          // the last sweep's candidates not refined yet (corrections)
  int pending_count_ = 0;
  int good_scans_ = 0;
  int bad_scans_ = 0;
  int stuck_scans_ = 0;
  double w_slow_ = 0.0, w_fast_ = 0.0;
  double match_ = 0.0;
  ParticleStats filter_stats_;  // at the last filter update, before resampling
  Estimate estimate_;
  LocalizerStats stats_;
};

// The bus message for an estimate.
msgs::PoseEstimate to_message(const Estimate& estimate, const msgs::Header& header) noexcept;

}  // namespace pp::localization
