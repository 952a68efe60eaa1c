// Histogram: bucket bounds, exact percentiles on known data, merge, overflow.
#include "rt/histogram.hpp"

#include <catch2/catch.hpp>

using pp::rt::Histogram;
using pp::rt::Nanos;

TEST_CASE("histogram: empty reports zeros", "[histogram]") {
  Histogram h;
  CHECK(h.count() == 0);
  CHECK(h.percentile(50) == 0);
  CHECK(h.max() == 0);
  CHECK(h.min() == 0);
  CHECK(h.mean() == 0.0);
}

TEST_CASE("histogram: buckets are exact below 64 ns and at most 1/32 wide above", "[histogram]") {
  for (Nanos v = 0; v < 64; ++v) {
    const auto b = Histogram::bucket_of(v);
    CHECK(Histogram::bucket_lower(b) == v);
    CHECK(Histogram::bucket_upper(b) == v);
  }
  CHECK(Histogram::bucket_of(64) == 64);
  CHECK(Histogram::bucket_lower(64) == 64);
  CHECK(Histogram::bucket_upper(64) == 65);
  for (Nanos v = 64; v < Histogram::kMaxValue; v = v * 5 / 4 + 7) {
    const auto b = Histogram::bucket_of(v);
    const Nanos lo = Histogram::bucket_lower(b), hi = Histogram::bucket_upper(b);
    CHECK(lo <= v);
    CHECK(v <= hi);
    CHECK(hi - lo + 1 <= lo / 32);
    if (hi < Histogram::kMaxValue) CHECK(Histogram::bucket_of(hi + 1) == b + 1);  // they tile
  }
  CHECK(Histogram::bucket_of(Histogram::kMaxValue) < Histogram::kBuckets);
}

TEST_CASE("histogram: percentiles of 1..63 are exact", "[histogram]") {
  Histogram h;
  for (Nanos v = 63; v >= 1; --v) h.record(v);
  CHECK(h.count() == 63);
  CHECK(h.percentile(0) == 1);
  CHECK(h.percentile(50) == 32);  // rank ceil(31.5) = 32
  CHECK(h.percentile(90) == 57);  // rank ceil(56.7) = 57
  CHECK(h.percentile(100) == 63);
  CHECK(h.min() == 1);
  CHECK(h.max() == 63);
  CHECK(h.mean() == Approx(32.0));
}

TEST_CASE("histogram: percentiles of a uniform 1..100000 ns sample", "[histogram]") {
  Histogram h;
  for (Nanos v = 1; v <= 100000; ++v) h.record(v);
  // The rank-r value lies in its bucket; the percentile is that bucket's upper bound (at most max).
  CHECK(h.percentile(50) == Histogram::bucket_upper(Histogram::bucket_of(50000)));
  CHECK(h.percentile(90) == Histogram::bucket_upper(Histogram::bucket_of(90000)));
  CHECK(Histogram::bucket_upper(Histogram::bucket_of(99000)) > 100000);
  CHECK(h.percentile(99) == 100000);
  CHECK(h.percentile(99.9) == 100000);
  CHECK(h.percentile(50) >= 50000);
  CHECK(h.percentile(50) <= 50000 + 50000 / 32);
  CHECK(h.percentile(100) == 100000);  // clamped to the true maximum
  CHECK(h.max() == 100000);
}

TEST_CASE("histogram: a 1 % tail shows at p99.5 and not at p98", "[histogram]") {
  Histogram h;
  for (int i = 0; i < 990; ++i) h.record(10'000);    // 10 us
  for (int i = 0; i < 10; ++i) h.record(5'000'000);  // 5 ms
  CHECK(h.percentile(98) == Histogram::bucket_upper(Histogram::bucket_of(10'000)));
  CHECK(h.percentile(99) == Histogram::bucket_upper(Histogram::bucket_of(10'000)));
  CHECK(h.percentile(99.5) == 5'000'000);
  CHECK(h.max() == 5'000'000);
}

TEST_CASE("histogram: merge equals recording everything in one", "[histogram]") {
  Histogram a, b, all;
  for (Nanos v = 1; v <= 500; ++v) {
    a.record(v * 1000);
    all.record(v * 1000);
  }
  for (Nanos v = 501; v <= 1000; ++v) {
    b.record(v * 1000);
    all.record(v * 1000);
  }
  a.merge(b);
  CHECK(a.count() == 1000);
  CHECK(a.max() == 1'000'000);
  CHECK(a.min() == 1000);
  for (double p : {1.0, 25.0, 50.0, 75.0, 99.0, 100.0}) CHECK(a.percentile(p) == all.percentile(p));
  Histogram copy = a;
  CHECK(copy.percentile(50) == a.percentile(50));
  a.reset();
  CHECK(a.count() == 0);
  CHECK(copy.count() == 1000);
}

TEST_CASE("histogram: negative values count as 0, huge ones overflow", "[histogram]") {
  Histogram h;
  h.record(-5);
  h.record(20 * pp::rt::kNanosPerSecond);
  CHECK(h.count() == 2);
  CHECK(h.overflows() == 1);
  CHECK(h.min() == 0);
  CHECK(h.max() == 20 * pp::rt::kNanosPerSecond);
  CHECK(h.percentile(50) == 0);
}
