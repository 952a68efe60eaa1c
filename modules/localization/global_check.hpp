// A global check of the localizer's hypothesis: while it tracks, a coarse sweep over every pose
// of the map (free positions on a lattice x a ring of headings) scores the current scan against
// the likelihood field, a slice of headings per scan, and keeps a pool of the best distinct
// poses. The lattice is coarse next to the peak of the true pose, so at the sweep's end each
// pooled pose is polished by a small hill climb on the same score before the best few are kept.
// The localizer then refines them (two per scan) and compares them with its track, which catches
// a pose that is confidently wrong (a self-similar hallway after a kidnapping), and finds the
// robot faster than the filter's global search when that has started: a converged filter has no
// particle near the truth, and a global one needs many updates to find it.
//
// A candidate is stored as a correction of odometry (map pose = correction o odometry pose), so
// the poses found on earlier scans of a sweep follow the robot's motion to the sweep's end.
// Every array is sized at construction; step() allocates nothing and its time is bounded by
// positions x headings_per_step x global_check_beams look-ups (plus, on the sweep's last slice,
// pool x 25 score evaluations x global_check_beams for the polish).
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "localization/likelihood_field.hpp"
#include "localization/localization_params.hpp"

namespace pp::localization {

struct GlobalCandidate {
  Pose2 correction;    // map pose = compose(correction, odometry pose)
  double score = 0.0;  // mean per-beam Gaussian agreement in [0, 1] at the scan it was found on
};

class GlobalCheck {
 public:
  GlobalCheck(const LikelihoodField& field, const LocalizationParams& params);

  // Forgets the sweep in progress and its candidates (after a re-localization, an odometry jump).
  void reset() noexcept;
  // Scores the next slice of headings with `count` robot-frame beam end points of a scan taken at
  // odometry pose `odom`. Returns true when that slice completed a sweep: candidates() then holds
  // the sweep's best distinct poses, best first, until the next step().
  bool step(const double* bx, const double* by, int count, const Pose2& odom) noexcept;

  // The sweep's score of one pose for a scan (tests, diagnostics).
  double score(const Pose2& pose, const double* bx, const double* by, int count) noexcept;

  const GlobalCandidate* candidates() const noexcept { return done_.data(); }
  int candidate_count() const noexcept { return done_count_; }
  int positions() const noexcept { return static_cast<int>(px_.size()); }
  int headings() const noexcept { return headings_; }
  // Slices a sweep takes (scans).
  int steps_per_sweep() const noexcept { return (headings_ + per_step_ - 1) / per_step_; }

 private:
  // Fills sbx_, sby_ with the beams scored; returns their number.
  int pick_beams(const double* bx, const double* by, int count) noexcept;
  void offer(const Pose2& pose, double score, const Pose2& odom) noexcept;
  // Score of a pose with the picked beams (sbx_, sby_).
  double score_picked(const Pose2& pose, int nb) const noexcept;
  void finish_sweep(int nb, const Pose2& odom) noexcept;
  float pool_bar() const noexcept;

  const LikelihoodField& field_;
  LocalizationParams params_;
  std::vector<float> px_, py_;  // lattice positions, in grid units (cell centres)
  int headings_ = 0;
  int per_step_ = 1;
  int next_heading_ = 0;
  std::vector<float> lut_;             // Gaussian agreement by coarse distance step
  std::vector<float> gx_, gy_;         // rotated beams of one heading, grid units (scratch)
  std::vector<double> sbx_, sby_;      // the subsampled beams (scratch)
  std::vector<GlobalCandidate> pool_;  // the sweep in progress, unsorted
  std::vector<Pose2> pool_now_;        // their poses at the odometry of the current step
  int pool_count_ = 0;
  std::vector<GlobalCandidate> done_;  // the last completed sweep, best first
  int done_count_ = 0;
};

}  // namespace pp::localization
