// RelocalizationWatch: compares each converged estimate with the previous converged one.
#include "planning/relocalization_watch.hpp"

#include <cmath>

namespace pp::planning {

bool RelocalizationWatch::relocalized(const Pose2& pose, bool converged) noexcept {
  bool suspect = false;
  if (converged) {
    if (converged_) {
      const double step = std::hypot(pose.x - last_.x, pose.y - last_.y);
      suspect = step > max_step_ || std::fabs(wrap_angle(pose.theta - last_.theta)) > max_turn_;
    } else {
      suspect = ever_converged_;  // regained: the track may now be a different one
    }
    ever_converged_ = true;
    last_ = pose;
  }
  converged_ = converged;
  return suspect;
}

}  // namespace pp::planning
