// Turns the robot's message stamps (its wall clock, ROS time) into the controller's monotonic time
// without trusting the two clocks to agree. The offset between them is taken from the fastest
// deliveries seen (the minimum of receipt minus stamp over a sliding window, so slow drift is
// followed); a stamp is then mapped to stamp + offset, never later than its receipt. A message
// much older or newer than that is refused; a shift that every message shows for a while is the
// robot's clock jumping, and the mapper re-anchors on it. Plain C++: one mapper per topic, used
// from one thread; no allocation.
#pragma once

#include <cstdint>

#include "ros_link/ros_convert.hpp"

namespace pp::ros_link {

struct StampLimits {
  int64_t max_lag_ns = 500'000'000;
  int64_t max_lead_ns = 500'000'000;
  int64_t reanchor_ns = 2'000'000'000;
  int64_t window_ns = 5'000'000'000;  // the offset is the minimum over one to two of these
};

struct MappedStamp {
  Refusal refusal = Refusal::none;  // none: stamp_ns is valid
  int64_t stamp_ns = 0;             // monotonic
  bool reanchored = false;          // this message moved the offset to a new clock
  bool unstamped = false;           // stamp 0: the receipt time was used
};

class StampMapper {
 public:
  explicit StampMapper(StampLimits limits = {}) noexcept : limits_(limits) {}

  // robot_ns: the message's stamp (ns of the robot's clock, 0 = not stamped); receipt_ns: the
  // monotonic time it arrived.
  MappedStamp map(int64_t robot_ns, int64_t receipt_ns) noexcept;

  bool anchored() const noexcept { return anchored_; }
  int64_t offset_ns() const noexcept;  // receipt minus stamp of the fastest recent delivery

 private:
  StampLimits limits_;
  bool anchored_ = false;
  int64_t window_start_ns_ = 0;
  int64_t current_min_ = 0;   // minimum offset in the current window
  int64_t previous_min_ = 0;  // and in the one before
  bool shifting_ = false;     // refused messages that agree on another offset
  int64_t shift_since_ns_ = 0;
  int64_t shift_offset_ = 0;
};

}  // namespace pp::ros_link
