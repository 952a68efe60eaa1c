// A thread's heartbeat with its latency and deadline statistics.
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

struct ThreadHealth {
  Header header;
  char name[32] = {};
  bool realtime = false;  // SCHED_FIFO granted; false: degraded to SCHED_OTHER
  uint64_t cycles = 0;
  uint64_t deadline_misses = 0;
  uint64_t skipped_cycles = 0;
  int64_t wakeup_p50_ns = 0;
  int64_t wakeup_p99_ns = 0;
  int64_t wakeup_max_ns = 0;
  int64_t exec_p50_ns = 0;
  int64_t exec_p99_ns = 0;
  int64_t exec_max_ns = 0;
};

}  // namespace pp::msgs
