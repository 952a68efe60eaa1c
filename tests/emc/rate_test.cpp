// emc::Rate sleeps to absolute deadlines: n sleeps at f Hz end no earlier than n periods after the
// start, and a loop far behind starts a new schedule instead of running a burst of short loops.
// Only lower bounds (clock_nanosleep never wakes early), so no timing threshold can flake.
#include <emc/rate.h>
#include <time.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

namespace {
long long monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}
}  // namespace

TEST_CASE("emc rate: five sleeps at 50 Hz take at least five periods", "[emc]") {
  const long long start = monotonic_ns();
  emc::Rate rate(50.0);
  for (int i = 0; i < 5; ++i) rate.sleep();
  CHECK(monotonic_ns() - start >= 100'000'000LL);
}

TEST_CASE("emc rate: far behind, the next period starts now", "[emc]") {
  emc::Rate rate(100.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // ten periods late
  const long long late = monotonic_ns();
  rate.sleep();  // returns at once and starts a new schedule
  rate.sleep();  // a whole period later; catching up would return at once
  CHECK(monotonic_ns() - late >= 10'000'000LL);
}
