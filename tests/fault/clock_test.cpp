// Clock jump of the wall clock (issue 4): stepping CLOCK_REALTIME cannot be done in a test (it
// needs CAP_SYS_TIME and would disturb every process on the machine). What makes it irrelevant is
// that every task's time comes from CLOCK_MONOTONIC (real time) or the simulated clock (lockstep);
// this checks that the real-time executor's clock is the monotonic one and that it reads
// CLOCK_MONOTONIC. (rt/log.cpp stamps log lines with CLOCK_REALTIME, for people only.)
#include "rt/clock.hpp"

#include <catch2/catch.hpp>
#include <ctime>

#include "rt/executor.hpp"

using namespace pp;

namespace {
rt::Nanos read(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<rt::Nanos>(ts.tv_sec) * rt::kNanosPerSecond + ts.tv_nsec;
}
}  // namespace

TEST_CASE("clock jump: rt::MonotonicClock reads CLOCK_MONOTONIC, not the wall clock") {
  rt::MonotonicClock clock;
  const rt::Nanos before = read(CLOCK_MONOTONIC);
  const rt::Nanos now = clock.now();
  const rt::Nanos after = read(CLOCK_MONOTONIC);
  CHECK(before <= now);
  CHECK(now <= after);
  // The wall clock counts from 1970; the monotonic one from boot: far apart unless the machine has
  // been up for decades, so reading the wrong clock would fail here.
  const rt::Nanos wall = read(CLOCK_REALTIME);
  CHECK(wall - now > rt::from_seconds(365.0 * 24 * 3600));
}

TEST_CASE("clock jump: the real-time executor runs every task on the monotonic clock") {
  rt::RealtimeExecutor executor;
  CHECK(dynamic_cast<rt::MonotonicClock*>(&executor.clock()) != nullptr);
}
