// Ring buffer of odometry poses with linear interpolation (angles through the short way round).
#include "safety/odometry_history.hpp"

#include <cmath>

namespace pp::safety {

bool is_odometry_jump(const Pose2& a, int64_t ta_ns, const Pose2& b, int64_t tb_ns,
                      const OdometryJumpLimits& limits) noexcept {
  const double dt = tb_ns > ta_ns ? (tb_ns - ta_ns) * 1e-9 : 0.0;
  const double moved = std::hypot(b.x - a.x, b.y - a.y);
  const double turned = std::fabs(wrap_angle(b.theta - a.theta));
  return !(moved <= limits.speed * dt + limits.distance) || !(turned <= limits.turn_rate * dt + limits.angle);
}

void OdometryHistory::push(int64_t stamp_ns, const Pose2& pose) noexcept {
  if (size_ > 0 && stamp_ns <= latest_stamp()) return;
  if (size_ < kCapacity) {
    samples_[(head_ + size_) % kCapacity] = {stamp_ns, pose};
    ++size_;
  } else {
    samples_[head_] = {stamp_ns, pose};
    head_ = (head_ + 1) % kCapacity;
  }
}

int64_t OdometryHistory::latest_stamp() const noexcept { return size_ ? at(size_ - 1).stamp_ns : 0; }
Pose2 OdometryHistory::latest_pose() const noexcept { return size_ ? at(size_ - 1).pose : Pose2{}; }

bool OdometryHistory::pose_at(int64_t stamp_ns, Pose2& out) const noexcept {
  if (size_ == 0 || stamp_ns < at(0).stamp_ns || stamp_ns > at(size_ - 1).stamp_ns) return false;
  for (std::size_t i = size_ - 1; i > 0; --i) {
    const Sample& lo = at(i - 1);
    const Sample& hi = at(i);
    if (stamp_ns < lo.stamp_ns) continue;
    const double f = static_cast<double>(stamp_ns - lo.stamp_ns) / static_cast<double>(hi.stamp_ns - lo.stamp_ns);
    out = {lo.pose.x + f * (hi.pose.x - lo.pose.x), lo.pose.y + f * (hi.pose.y - lo.pose.y),
           wrap_angle(lo.pose.theta + f * wrap_angle(hi.pose.theta - lo.pose.theta))};
    return true;
  }
  out = at(0).pose;  // stamp_ns equals the only (or the oldest) sample
  return true;
}

}  // namespace pp::safety
