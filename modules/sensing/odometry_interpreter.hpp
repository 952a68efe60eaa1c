// Odometry interpretation: the motion between consecutive wheel-odometry readings, with heading
// wrap-around handled and jumps (a motion no real base can make in one period) flagged and left out
// of a clean, integrated odometry pose.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "core/robot.hpp"
#include "msgs/odometry.hpp"

namespace pp::sensing {

struct OdometryParams {
  double max_speed = robot::kMaxSpeed;    // m/s the base can reach
  double max_turn = robot::kMaxTurnRate;  // rad/s
  double margin = 2.0;                    // factor on both before a delta counts as a jump
  // Added to the allowed motion so timestamp jitter on a short period does not raise false jumps.
  double position_slack = 0.005;  // m
  double angle_slack = 0.005;     // rad
};

enum class OdometryStatus : uint8_t {
  kFirst,              // first reading: the reference, no delta
  kOk,                 // delta integrated
  kJump,               // delta too large for dt: not integrated; this reading is the new reference
  kNonMonotonicStamp,  // dt <= 0: not integrated; the reference is kept
};

struct OdometryStep {
  OdometryStatus status = OdometryStatus::kFirst;
  Pose2 delta;      // motion in the previous reading's robot frame; theta wrapped to (-pi, pi]
  double dt = 0.0;  // s since the reference reading
  Pose2 clean;      // integrated odometry pose without jumps (odometry frame)
  bool integrated() const noexcept { return status == OdometryStatus::kOk; }
};

struct OdometryCounters {
  uint64_t readings = 0;
  uint64_t jumps = 0;
  uint64_t non_monotonic_stamps = 0;
};

// Motion from pose a to pose b, expressed in a's frame, heading difference wrapped.
Pose2 odometry_delta(const Pose2& a, const Pose2& b) noexcept;

class OdometryInterpreter {
 public:
  explicit OdometryInterpreter(const OdometryParams& params = {}) noexcept;

  OdometryStep update(const msgs::Odometry& in) noexcept;

  // The clean pose: starts at the first reading's pose, then composes every integrated delta.
  const Pose2& clean_pose() const noexcept { return clean_; }
  const OdometryCounters& counters() const noexcept { return counters_; }
  void reset() noexcept;

 private:
  OdometryParams params_;
  OdometryCounters counters_;
  bool have_reference_ = false;
  int64_t reference_stamp_ns_ = 0;
  Pose2 reference_;
  Pose2 clean_;
};

}  // namespace pp::sensing
