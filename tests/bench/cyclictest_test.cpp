// The cyclictest histogram parser, on output as cyclictest 2.40 prints it with -q -h.
#include "bench/cyclictest.hpp"

#include <catch2/catch.hpp>

using namespace pp::bench;

namespace {
const char* kOutput =
    "# /dev/cpu_dma_latency set to 0us\n"
    "# Histogram\n"
    "000000 000000\n"
    "000025 000002\n"
    "000026 000005\n"
    "000199 000001\n"
    "# Total: 000000010\n"
    "# Min Latencies: 00025\n"
    "# Avg Latencies: 00068\n"
    "# Max Latencies: 01924\n"
    "# Histogram Overflows: 00002\n"
    "# Histogram Overflow at cycle number:\n"
    "# Thread 0: 00074 00084\n";
}

TEST_CASE("parse_cyclictest reads the histogram and the summary lines") {
  auto r = parse_cyclictest(kOutput);
  REQUIRE(r.ok());
  REQUIRE(r->bins.size() == 4);
  CHECK(r->bins[1].lower == 25.0);
  CHECK(r->bins[1].upper == 26.0);
  CHECK(r->bins[1].count == 2);
  CHECK(r->bins[3].lower == 199.0);
  CHECK(r->total == 10);
  CHECK(r->overflows == 2);
  CHECK(r->min_us == 25.0);
  CHECK(r->avg_us == 68.0);
  CHECK(r->max_us == 1924.0);
  // 10 values: 2 at 25, 5 at 26, 1 at 199, 2 above the histogram.
  const Summary s = summarize_bins(r->bins, r->overflows, r->min_us, r->max_us, r->avg_us);
  CHECK(s.n == 10);
  CHECK(s.p50 == 27.0);    // rank 5 is in the 26 us bin: upper bound 27
  CHECK(s.p99 == 1924.0);  // rank 10 is an overflow: the true max
}

TEST_CASE("parse_cyclictest refuses output without a histogram or summary") {
  CHECK_FALSE(parse_cyclictest("T: 0 ( 1234) P:80 I:1000 C:   1000 Min: 25 Act: 60 Avg: 68 Max: 1924\n").ok());
  CHECK_FALSE(parse_cyclictest("000025 000002\n").ok());  // no summary
  const auto e = parse_cyclictest("");
  REQUIRE_FALSE(e.ok());
  CHECK(e.error().find("histogram") != std::string::npos);
}

TEST_CASE("cyclictest_command asks for the same priority and interval, memory locked, quiet, histogram") {
  CyclictestOptions o;
  o.priority = 70;
  o.interval_us = 500;
  o.loops = 1234;
  o.histogram_max_us = 300;
  CHECK(cyclictest_command(o) == "/usr/bin/cyclictest -m -p 70 -i 500 -l 1234 -q -h 300");
}

TEST_CASE("run_cyclictest says so when the program is missing") {
  CyclictestOptions o;
  o.path = "/nonexistent/cyclictest";
  const auto r = run_cyclictest(o);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() == "/nonexistent/cyclictest not found (install rt-tests)");
}
