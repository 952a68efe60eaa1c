// Time for the runtime: the same tasks run on the real monotonic clock or on a simulated clock that a
// driver (the simulator, a test) moves forward, so timing behaviour can be tested deterministically.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

namespace pp::rt {

using Nanos = int64_t;

constexpr Nanos kNanosPerMicro = 1'000;
constexpr Nanos kNanosPerMilli = 1'000'000;
constexpr Nanos kNanosPerSecond = 1'000'000'000;
constexpr Nanos kNever = std::numeric_limits<Nanos>::max() / 4;  // "no sample yet" ages, "no release"

constexpr Nanos from_millis(double ms) noexcept { return static_cast<Nanos>(ms * 1e6); }
constexpr Nanos from_seconds(double s) noexcept { return static_cast<Nanos>(s * 1e9); }
constexpr double to_micros(Nanos t) noexcept { return static_cast<double>(t) / 1e3; }
constexpr double to_seconds(Nanos t) noexcept { return static_cast<double>(t) / 1e9; }

// CLOCK_MONOTONIC in nanoseconds.
Nanos monotonic_now() noexcept;

class Clock {
 public:
  virtual ~Clock() = default;
  virtual Nanos now() const noexcept = 0;
  // Blocks until now() >= t. May return early after interrupt(); callers re-check their condition.
  virtual void sleep_until(Nanos t) noexcept = 0;
  virtual bool simulated() const noexcept = 0;
  // Makes current sleep_until calls return early (used by executors to stop promptly).
  virtual void interrupt() noexcept {}
};

// CLOCK_MONOTONIC; sleeps with clock_nanosleep(TIMER_ABSTIME), so periods do not drift.
class MonotonicClock final : public Clock {
 public:
  Nanos now() const noexcept override { return monotonic_now(); }
  void sleep_until(Nanos t) noexcept override;
  bool simulated() const noexcept override { return false; }
};

// The process-wide monotonic clock.
MonotonicClock& monotonic_clock() noexcept;

// Simulated time, moved forward only by a driver (advance_to). Sleepers wake when the time reaches
// their target, on interrupt(), or for good after shutdown().
class SimClock final : public Clock {
 public:
  explicit SimClock(Nanos start = 0) : now_(start) { targets_.reserve(64); }

  Nanos now() const noexcept override;
  void sleep_until(Nanos t) noexcept override;
  bool simulated() const noexcept override { return true; }
  void interrupt() noexcept override;

  // Moves the time to t (never backwards) and wakes every sleeper whose target is reached.
  void advance_to(Nanos t) noexcept;
  void advance_by(Nanos dt) noexcept { advance_to(now() + dt); }
  // Releases every sleeper now and later; sleep_until returns immediately afterwards.
  void shutdown() noexcept;
  bool is_shut_down() const noexcept;

  // For drivers: how many threads sleep towards a target still in the future, the earliest such
  // target (kNever if none), and a wait (in real time, bounded by timeout_ms) until at least n sleep.
  std::size_t blocked() const noexcept;
  Nanos next_wakeup() const noexcept;
  bool wait_blocked(std::size_t n, int64_t timeout_ms = 10'000) const noexcept;

 private:
  std::size_t blocked_locked() const noexcept;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  Nanos now_;
  bool shut_down_ = false;
  uint64_t interrupts_ = 0;
  std::vector<Nanos> targets_;  // one entry per sleeping thread
};

}  // namespace pp::rt
