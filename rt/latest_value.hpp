// A lock-free hand-over of the newest value from one thread to another in the same process: a
// triple buffer (the writer fills its own slot and swaps it in; the reader swaps the newest out),
// so neither ever waits, blocks or sees a half-written value. The safety monitor hands the base its
// command this way: unlike a bus topic, no other program can write to it, and no flood of samples
// from elsewhere can push the monitor's command out of a queue before the base reads it.
#pragma once

#include <atomic>
#include <cstdint>
#include <type_traits>

namespace pp::rt {

template <typename T>
class LatestValue {
  static_assert(std::is_trivially_copyable_v<T>, "handed over by copy");

 public:
  // One writer thread.
  void write(const T& value) noexcept {
    slots_[back_] = value;
    back_ = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex;
  }
  // One reader thread: true, and `out` set, if a value was written since the last read.
  bool read(T& out) noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    out = slots_[front_];
    return true;
  }

 private:
  static constexpr uint8_t kIndex = 0x3;
  static constexpr uint8_t kFresh = 0x4;
  T slots_[3] = {};
  std::atomic<uint8_t> middle_{1};  // slot index, plus kFresh when the writer put a value there
  uint8_t back_ = 0;                // the writer's
  uint8_t front_ = 2;               // the reader's
};

}  // namespace pp::rt
