// Odometry interpretation (see odometry_interpreter.hpp).
#include "sensing/odometry_interpreter.hpp"

#include <cmath>

namespace pp::sensing {

Pose2 odometry_delta(const Pose2& a, const Pose2& b) noexcept {
  const Vec2 d = rotate(Vec2{b.x - a.x, b.y - a.y}, -a.theta);
  return {d.x, d.y, wrap_angle(b.theta - a.theta)};
}

OdometryInterpreter::OdometryInterpreter(const OdometryParams& params) noexcept : params_(params) {}

void OdometryInterpreter::reset() noexcept {
  have_reference_ = false;
  reference_stamp_ns_ = 0;
  reference_ = {};
  clean_ = {};
}

OdometryStep OdometryInterpreter::update(const msgs::Odometry& in) noexcept {
  ++counters_.readings;
  OdometryStep step;
  const Pose2 pose{in.x, in.y, in.theta};
  const bool finite = std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta);
  if (!have_reference_ && !finite) {
    ++counters_.jumps;
    step.status = OdometryStatus::kJump;
    step.clean = clean_;
    return step;
  }
  if (!have_reference_) {
    have_reference_ = true;
    reference_stamp_ns_ = in.header.stamp_ns;
    reference_ = pose;
    clean_ = {pose.x, pose.y, wrap_angle(pose.theta)};
    step.status = OdometryStatus::kFirst;
    step.clean = clean_;
    return step;
  }

  step.dt = static_cast<double>(in.header.stamp_ns - reference_stamp_ns_) * 1e-9;
  step.delta = odometry_delta(reference_, pose);
  if (!(step.dt > 0.0)) {
    ++counters_.non_monotonic_stamps;
    step.status = OdometryStatus::kNonMonotonicStamp;
    step.clean = clean_;
    return step;
  }

  const double travel = std::hypot(step.delta.x, step.delta.y);
  const double allowed_travel = params_.max_speed * params_.margin * step.dt + params_.position_slack;
  const double allowed_turn = params_.max_turn * params_.margin * step.dt + params_.angle_slack;
  // NaN in the reading fails both comparisons and counts as a jump.
  const bool plausible = travel <= allowed_travel && std::fabs(step.delta.theta) <= allowed_turn;
  reference_stamp_ns_ = in.header.stamp_ns;
  if (plausible) {
    reference_ = pose;
    clean_ = compose(clean_, step.delta);
    step.status = OdometryStatus::kOk;
  } else {
    ++counters_.jumps;
    step.status = OdometryStatus::kJump;
    // A NaN reading cannot serve as the next reference; keep the old one then.
    if (finite) reference_ = pose;
  }
  step.clean = clean_;
  return step;
}

}  // namespace pp::sensing
