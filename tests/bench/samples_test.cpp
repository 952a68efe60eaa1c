// Percentile summaries: nearest rank from samples, bin upper bounds from histograms, and the
// executor's own histogram as a series.
#include "bench/samples.hpp"

#include <catch2/catch.hpp>

#include "bench/loop_latency.hpp"
#include "bench/section.hpp"

using namespace pp::bench;

TEST_CASE("summarize gives nearest-rank percentiles of every sample") {
  std::vector<double> v;
  for (int i = 1000; i >= 1; --i) v.push_back(i);  // unsorted on purpose
  const Summary s = summarize(v);
  CHECK(s.n == 1000);
  CHECK(s.min == 1.0);
  CHECK(s.p50 == 500.0);
  CHECK(s.p99 == 990.0);
  CHECK(s.p999 == 999.0);  // rank 999, not 1000: 99.9 % of 1000 with rounding allowed for
  CHECK(s.max == 1000.0);
  CHECK(s.mean == Approx(500.5));
}

TEST_CASE("summarize of one sample and of none") {
  const Summary one = summarize({42.0});
  CHECK(one.n == 1);
  CHECK(one.p50 == 42.0);
  CHECK(one.p999 == 42.0);
  const Summary none = summarize({});
  CHECK(none.n == 0);
  CHECK(none.max == 0.0);
  CHECK(percentile_sorted({}, 50.0) == 0.0);
}

TEST_CASE("summarize_bins reports the upper bound of the bin holding the rank") {
  const std::vector<Bin> bins = {{10, 11, 50}, {11, 12, 49}, {40, 41, 1}};
  const Summary s = summarize_bins(bins, 0, 10.2, 40.5, 11.3);
  CHECK(s.n == 100);
  CHECK(s.p50 == 11.0);   // rank 50 is the last of the first bin
  CHECK(s.p99 == 12.0);   // rank 99 is in the second
  CHECK(s.p999 == 40.5);  // rank 100 is in the last bin, whose bound 41 is clamped to the true max
  CHECK(s.min == 10.2);
  CHECK(s.mean == 11.3);
}

TEST_CASE("summarize_bins: a rank among the overflows reports the true maximum") {
  const std::vector<Bin> bins = {{1, 2, 90}};
  const Summary s = summarize_bins(bins, 10, 1.5, 5000.0, 3.0);
  CHECK(s.n == 100);
  CHECK(s.p50 == 2.0);
  CHECK(s.p99 == 5000.0);
  CHECK(summarize_bins({}, 0, 0, 0, 0).n == 0);
}

TEST_CASE("ratio divides the p50s and the p99s") {
  Series a = make_series("a", "a", {2, 4, 6, 8});
  Series b = make_series("b", "b", {1, 2, 3, 4});
  const Ratio r = ratio("a_over_b", "a / b", a, b);
  CHECK(r.p50 == 2.0);
  CHECK(r.p99 == 2.0);
  const Ratio zero = ratio("x", "x", a, make_series("empty", "e", {}));
  CHECK(zero.p99 == 0.0);
}

TEST_CASE("an rt::Histogram becomes a series with its exact extremes and its buckets") {
  pp::rt::Histogram h;
  for (int i = 0; i < 99; ++i) h.record(50'000);  // 50 us
  h.record(2'000'000);                            // 2 ms
  const Series s = series_from_histogram("k", "label", h);
  CHECK(s.summary.n == 100);
  CHECK(s.summary.min == 50.0);
  CHECK(s.summary.max == 2000.0);
  CHECK(s.summary.p50 == pp::rt::to_micros(h.percentile(50.0)));
  CHECK(s.summary.p99 == pp::rt::to_micros(h.percentile(99.0)));
  CHECK(s.summary.p999 == 2000.0);
  REQUIRE(s.bins.size() == 2);
  CHECK(s.bins[0].count == 99);
  CHECK(s.bins[0].lower <= 50.0);
  CHECK(s.bins[0].upper > 50.0);
  CHECK(s.bins[1].count == 1);
  CHECK(s.bins[1].lower <= 2000.0);
  CHECK(s.bins[1].upper > 2000.0);
}
