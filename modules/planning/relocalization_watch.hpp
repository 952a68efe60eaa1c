// Tells when the localization estimate was replaced rather than moved: a jump between two looks
// that no motion of the robot explains (the localizer switched to another hypothesis), or
// convergence regained after it had been lost. What the costmap learned from the laser under the
// old estimate was drawn at the wrong place (a kidnapped robot's scans in the wrong room can
// block every route) and must be forgotten.
#pragma once

#include "core/geometry.hpp"

namespace pp::planning {

class RelocalizationWatch {
 public:
  // max_step_m / max_turn_rad: more than the robot can move between two looks (planning looks
  // every 0.2 s: 0.1 m and 0.24 rad at full speed).
  explicit RelocalizationWatch(double max_step_m = 0.4, double max_turn_rad = 0.6) noexcept
      : max_step_(max_step_m), max_turn_(max_turn_rad) {}

  // The estimate seen now. True if what was learned under the previous estimate is suspect.
  bool relocalized(const Pose2& pose, bool converged) noexcept;

 private:
  double max_step_;
  double max_turn_;
  bool ever_converged_ = false;
  bool converged_ = false;
  Pose2 last_{};
};

}  // namespace pp::planning
