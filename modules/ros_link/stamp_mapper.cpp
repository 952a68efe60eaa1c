// The sliding-minimum clock offset and the refusal / re-anchoring rules of StampMapper.
#include "ros_link/stamp_mapper.hpp"

#include <algorithm>

namespace pp::ros_link {

int64_t StampMapper::offset_ns() const noexcept { return std::min(current_min_, previous_min_); }

MappedStamp StampMapper::map(int64_t robot_ns, int64_t receipt_ns) noexcept {
  MappedStamp out;
  if (robot_ns == 0) {
    out.stamp_ns = receipt_ns;
    out.unstamped = true;
    return out;
  }
  const int64_t sample = receipt_ns - robot_ns;  // latency plus the clocks' offset
  bool reanchor = !anchored_;
  if (anchored_) {
    const int64_t lag = sample - offset_ns();  // > 0: older than the fastest delivery
    if (lag > limits_.max_lag_ns || lag < -limits_.max_lead_ns) {
      // Refused, unless every message has shown the same shift for reanchor_ns: a clock jump.
      if (!shifting_ || sample - shift_offset_ > limits_.max_lag_ns || shift_offset_ - sample > limits_.max_lead_ns) {
        shifting_ = true;
        shift_since_ns_ = receipt_ns;
        shift_offset_ = sample;
      }
      shift_offset_ = std::min(shift_offset_, sample);
      if (receipt_ns - shift_since_ns_ < limits_.reanchor_ns) {
        out.refusal = lag > 0 ? Refusal::stale_stamp : Refusal::future_stamp;
        return out;
      }
      reanchor = true;
      out.reanchored = true;
    }
  }
  if (reanchor) {
    anchored_ = true;
    window_start_ns_ = receipt_ns;
    current_min_ = previous_min_ = shifting_ ? std::min(shift_offset_, sample) : sample;
  }
  shifting_ = false;
  if (receipt_ns - window_start_ns_ >= limits_.window_ns) {
    previous_min_ = current_min_;
    current_min_ = sample;
    window_start_ns_ = receipt_ns;
  }
  current_min_ = std::min(current_min_, sample);
  out.stamp_ns = std::min(receipt_ns, robot_ns + offset_ns());
  return out;
}

}  // namespace pp::ros_link
