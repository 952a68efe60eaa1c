// SimClock: sleepers wake exactly when a driver reaches their time, on interrupt, on shutdown.
#include <atomic>
#include <catch2/catch.hpp>
#include <thread>

#include "rt/clock.hpp"

using namespace pp::rt;

TEST_CASE("sim clock: a sleeper wakes when the driver reaches its time", "[sim_clock]") {
  SimClock clock(100);
  CHECK(clock.simulated());
  CHECK(clock.now() == 100);
  clock.sleep_until(50);  // in the past: returns at once
  std::atomic<Nanos> woke{-1};
  std::thread sleeper([&] {
    clock.sleep_until(300);
    woke = clock.now();
  });
  REQUIRE(clock.wait_blocked(1));
  CHECK(clock.next_wakeup() == 300);
  clock.advance_to(299);
  CHECK(clock.blocked() == 1);
  CHECK(woke.load() == -1);
  clock.advance_to(250);  // never backwards
  CHECK(clock.now() == 299);
  clock.advance_to(300);
  sleeper.join();
  CHECK(woke.load() == 300);
  CHECK(clock.blocked() == 0);
  CHECK(clock.next_wakeup() == kNever);
}

TEST_CASE("sim clock: interrupt and shutdown release sleepers", "[sim_clock]") {
  SimClock clock;
  std::thread a([&] { clock.sleep_until(1000); });
  REQUIRE(clock.wait_blocked(1));
  clock.interrupt();
  a.join();
  CHECK(clock.now() == 0);
  std::thread b([&] { clock.sleep_until(1000); });
  REQUIRE(clock.wait_blocked(1));
  clock.shutdown();
  b.join();
  CHECK(clock.is_shut_down());
  clock.sleep_until(5000);  // returns immediately after shutdown
  CHECK(clock.now() == 0);
}

TEST_CASE("monotonic clock: sleeps to an absolute time", "[clock]") {
  MonotonicClock& clock = monotonic_clock();
  CHECK_FALSE(clock.simulated());
  const Nanos target = clock.now() + 2 * kNanosPerMilli;
  clock.sleep_until(target);
  CHECK(clock.now() >= target);
}
