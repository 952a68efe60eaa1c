// The last few odometry poses, to move a scan to the present (where was the robot when the scan was
// taken, relative to now?), and the plausibility test that flags odometry jumps.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/geometry.hpp"

namespace pp::safety {

struct OdometryJumpLimits {
  double speed = 1.0;      // m/s
  double distance = 0.02;  // m on top of speed * dt
  double turn_rate = 3.0;  // rad/s
  double angle = 0.1;      // rad on top of turn_rate * dt
};

// True when going from a (at ta) to b (at tb) needs a motion no base can make; dt <= 0 allows only the slack.
bool is_odometry_jump(const Pose2& a, int64_t ta_ns, const Pose2& b, int64_t tb_ns,
                      const OdometryJumpLimits& limits) noexcept;

class OdometryHistory {
 public:
  static constexpr std::size_t kCapacity = 32;  // about 1 s at 30 Hz

  void clear() noexcept { size_ = 0; }
  // Appends a sample; samples must come with increasing stamps (older ones are ignored).
  void push(int64_t stamp_ns, const Pose2& pose) noexcept;
  bool empty() const noexcept { return size_ == 0; }
  int64_t latest_stamp() const noexcept;
  Pose2 latest_pose() const noexcept;
  // The pose at stamp_ns, interpolated between the samples around it; false if outside the history.
  bool pose_at(int64_t stamp_ns, Pose2& out) const noexcept;

 private:
  struct Sample {
    int64_t stamp_ns = 0;
    Pose2 pose;
  };
  const Sample& at(std::size_t i) const noexcept { return samples_[(head_ + i) % kCapacity]; }  // 0 = oldest

  std::array<Sample, kCapacity> samples_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace pp::safety
