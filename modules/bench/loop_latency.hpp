// Wake-up latency of a periodic real-time thread at 1 kHz: the project's RealtimeExecutor running
// one task (its own wake-up histogram, TaskStats::wakeup: start - release), and, in the same run,
// rt-tests' cyclictest at the same priority and interval; the ratio of their p99s.
#pragma once

#include <cstddef>
#include <string>

#include "bench/section.hpp"
#include "rt/histogram.hpp"

namespace pp::bench {

struct LoopOptions {
  std::size_t cycles = 10000;  // measured cycles of each, after 100 warm-up cycles of ours
  int period_us = 1000;
  int priority = 80;     // SCHED_FIFO priority of both
  bool realtime = true;  // false: our thread on SCHED_OTHER (cyclictest still asks for FIFO)
  bool cyclictest = true;
  std::string cyclictest_path = "/usr/bin/cyclictest";
};

Section run_loop(const LoopOptions& options, const Progress& progress);

// The executor's histogram as a series: exact min/max/mean, percentiles as bucket bounds
// (within 3.1 %), every non-empty bucket as a bin; microseconds.
Series series_from_histogram(std::string key, std::string label, const rt::Histogram& h);

}  // namespace pp::bench
