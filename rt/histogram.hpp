// A fixed-bucket latency histogram (log-linear, 0 to 10 s in nanoseconds): record() is wait-free
// and never allocates, so real-time threads can call it every cycle while a health thread reads.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "rt/clock.hpp"

namespace pp::rt {

class Histogram {
 public:
  // Values below 2^kSubBits land in exact buckets; above, each power of two is split into
  // 2^kSubBits buckets, so a bucket is at most 1/32 (3.1 %) of its value wide.
  static constexpr int kSubBits = 5;
  static constexpr int64_t kSub = int64_t{1} << kSubBits;
  static constexpr Nanos kMaxValue = 10 * kNanosPerSecond;  // larger values count in the last bucket
  static constexpr int kMaxExponent = 33;                   // 2^33 <= kMaxValue < 2^34
  static constexpr std::size_t kBuckets = static_cast<std::size_t>(kSub * (kMaxExponent - kSubBits + 2));

  Histogram() noexcept;
  Histogram(const Histogram& other) noexcept;
  Histogram& operator=(const Histogram& other) noexcept;

  // Records one value; negative values count as 0, values above kMaxValue as kMaxValue (and in
  // overflows()); max() keeps the true maximum.
  void record(Nanos value) noexcept;
  void merge(const Histogram& other) noexcept;
  void reset() noexcept;

  uint64_t count() const noexcept { return count_.load(std::memory_order_relaxed); }
  uint64_t overflows() const noexcept { return overflows_.load(std::memory_order_relaxed); }
  Nanos max() const noexcept;  // 0 when empty
  Nanos min() const noexcept;  // 0 when empty
  double mean() const noexcept;
  // The smallest bucket bound with at least p % of the values at or below it, clamped to
  // [min(), max()]; p in [0, 100]. Exact for values below 64 ns, within 3.1 % above. 0 when empty.
  Nanos percentile(double p) const noexcept;

  // Values counted in one bucket (for plots and exports of the whole distribution).
  uint64_t bucket_count(std::size_t bucket) const noexcept {
    return bucket < kBuckets ? buckets_[bucket].load(std::memory_order_relaxed) : 0;
  }

  static std::size_t bucket_of(Nanos value) noexcept;
  static Nanos bucket_lower(std::size_t bucket) noexcept;
  static Nanos bucket_upper(std::size_t bucket) noexcept;  // inclusive

 private:
  std::array<std::atomic<uint64_t>, kBuckets> buckets_;
  std::atomic<uint64_t> count_{0};
  std::atomic<uint64_t> overflows_{0};
  std::atomic<int64_t> sum_{0};
  std::atomic<Nanos> min_;
  std::atomic<Nanos> max_;
};

}  // namespace pp::rt
