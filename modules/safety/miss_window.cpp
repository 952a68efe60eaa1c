// Ring of (stamp, new misses). Once more increments arrive within a window than the ring holds, the
// sum already exceeds any allowed count (< kCapacity), so dropping the oldest never hides a fault.
#include "safety/miss_window.hpp"

namespace pp::safety {

void MissWindow::update(int64_t stamp_ns, uint64_t total) noexcept {
  if (have_total_ && total > last_total_) {
    entries_[head_] = {stamp_ns, total - last_total_};
    head_ = (head_ + 1) % kCapacity;
    if (size_ < kCapacity) ++size_;
  }
  last_total_ = total;
  have_total_ = true;
}

uint64_t MissWindow::misses_within(int64_t now_ns, int64_t window_ns) const noexcept {
  uint64_t sum = 0;
  for (std::size_t i = 0; i < size_; ++i) {
    const Entry& e = entries_[(head_ + kCapacity - 1 - i) % kCapacity];
    if (e.stamp_ns > now_ns - window_ns) sum += e.misses;  // future stamps count too: fail safe
  }
  return sum;
}

}  // namespace pp::safety
