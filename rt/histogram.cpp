// Log-linear bucket arithmetic and percentile lookup.
#include "rt/histogram.hpp"

#include <algorithm>
#include <cmath>

namespace pp::rt {

namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;

int floor_log2(uint64_t v) noexcept { return 63 - __builtin_clzll(v); }
}  // namespace

Histogram::Histogram() noexcept { reset(); }

Histogram::Histogram(const Histogram& other) noexcept {
  reset();
  merge(other);
}

Histogram& Histogram::operator=(const Histogram& other) noexcept {
  if (this != &other) {
    reset();
    merge(other);
  }
  return *this;
}

void Histogram::reset() noexcept {
  for (auto& b : buckets_) b.store(0, kRelaxed);
  count_.store(0, kRelaxed);
  overflows_.store(0, kRelaxed);
  sum_.store(0, kRelaxed);
  min_.store(kNever, kRelaxed);
  max_.store(0, kRelaxed);
}

std::size_t Histogram::bucket_of(Nanos value) noexcept {
  if (value < 0) value = 0;
  if (value > kMaxValue) value = kMaxValue;
  const auto v = static_cast<uint64_t>(value);
  if (v < static_cast<uint64_t>(kSub)) return static_cast<std::size_t>(v);
  const int e = floor_log2(v);
  const uint64_t sub = (v >> (e - kSubBits)) & static_cast<uint64_t>(kSub - 1);
  return static_cast<std::size_t>(kSub * (e - kSubBits + 1) + static_cast<int64_t>(sub));
}

Nanos Histogram::bucket_lower(std::size_t bucket) noexcept {
  const auto b = static_cast<int64_t>(bucket);
  if (b < kSub) return b;
  const int64_t e = b / kSub + kSubBits - 1;
  const int64_t sub = b % kSub;
  return (kSub + sub) << (e - kSubBits);
}

Nanos Histogram::bucket_upper(std::size_t bucket) noexcept {
  const auto b = static_cast<int64_t>(bucket);
  if (b < kSub) return b;
  const int64_t e = b / kSub + kSubBits - 1;
  return bucket_lower(bucket) + (int64_t{1} << (e - kSubBits)) - 1;
}

void Histogram::record(Nanos value) noexcept {
  if (value < 0) value = 0;
  if (value > kMaxValue) overflows_.fetch_add(1, kRelaxed);
  buckets_[bucket_of(value)].fetch_add(1, kRelaxed);
  count_.fetch_add(1, kRelaxed);
  sum_.fetch_add(std::min(value, kMaxValue), kRelaxed);
  // Single writer per histogram in practice; the loops keep it correct with several.
  Nanos seen = max_.load(kRelaxed);
  while (value > seen && !max_.compare_exchange_weak(seen, value, kRelaxed)) {
  }
  seen = min_.load(kRelaxed);
  while (value < seen && !min_.compare_exchange_weak(seen, value, kRelaxed)) {
  }
}

void Histogram::merge(const Histogram& other) noexcept {
  for (std::size_t i = 0; i < kBuckets; ++i) {
    const uint64_t n = other.buckets_[i].load(kRelaxed);
    if (n != 0) buckets_[i].fetch_add(n, kRelaxed);
  }
  count_.fetch_add(other.count_.load(kRelaxed), kRelaxed);
  overflows_.fetch_add(other.overflows_.load(kRelaxed), kRelaxed);
  sum_.fetch_add(other.sum_.load(kRelaxed), kRelaxed);
  if (other.count() == 0) return;
  const Nanos omax = other.max_.load(kRelaxed);
  Nanos seen = max_.load(kRelaxed);
  while (omax > seen && !max_.compare_exchange_weak(seen, omax, kRelaxed)) {
  }
  const Nanos omin = other.min_.load(kRelaxed);
  seen = min_.load(kRelaxed);
  while (omin < seen && !min_.compare_exchange_weak(seen, omin, kRelaxed)) {
  }
}

Nanos Histogram::max() const noexcept { return count() == 0 ? 0 : max_.load(kRelaxed); }

Nanos Histogram::min() const noexcept { return count() == 0 ? 0 : min_.load(kRelaxed); }

double Histogram::mean() const noexcept {
  const uint64_t n = count();
  return n == 0 ? 0.0 : static_cast<double>(sum_.load(kRelaxed)) / static_cast<double>(n);
}

Nanos Histogram::percentile(double p) const noexcept {
  // Sum the buckets rather than trusting count_, so a concurrent record() cannot push the rank
  // past the buckets read.
  uint64_t total = 0;
  for (const auto& b : buckets_) total += b.load(kRelaxed);
  if (total == 0) return 0;
  p = std::clamp(p, 0.0, 100.0);
  // Multiply first and allow for rounding, so 99.9 % of 100000 is rank 99900, not 99901.
  auto rank = static_cast<uint64_t>(std::ceil(p * static_cast<double>(total) / 100.0 - 1e-9));
  rank = std::clamp<uint64_t>(rank, 1, total);
  uint64_t seen = 0;
  std::size_t bucket = kBuckets - 1;
  for (std::size_t i = 0; i < kBuckets; ++i) {
    seen += buckets_[i].load(kRelaxed);
    if (seen >= rank) {
      bucket = i;
      break;
    }
  }
  return std::clamp(bucket_upper(bucket), min(), max());
}

}  // namespace pp::rt
