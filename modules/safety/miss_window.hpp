// Counts a thread's deadline misses within a sliding time window, from the running totals its
// heartbeats report (msgs::ThreadHealth::deadline_misses).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace pp::safety {

class MissWindow {
 public:
  static constexpr std::size_t kCapacity = 64;  // increments kept; exceeds any allowed miss count

  // Feeds the running total from a heartbeat stamped stamp_ns. The first total, and a total lower than
  // the last (the thread restarted), only set the baseline.
  void update(int64_t stamp_ns, uint64_t total) noexcept;
  // Misses reported with a stamp after now_ns - window_ns.
  uint64_t misses_within(int64_t now_ns, int64_t window_ns) const noexcept;

 private:
  struct Entry {
    int64_t stamp_ns = 0;
    uint64_t misses = 0;
  };
  std::array<Entry, kCapacity> entries_{};
  std::size_t head_ = 0;  // next write
  std::size_t size_ = 0;
  uint64_t last_total_ = 0;
  bool have_total_ = false;
};

}  // namespace pp::safety
