// Monotonic and simulated clocks.
#include "rt/clock.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <ctime>

namespace pp::rt {

Nanos monotonic_now() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Nanos>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
}

void MonotonicClock::sleep_until(Nanos t) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t / kNanosPerSecond);
  ts.tv_nsec = static_cast<long>(t % kNanosPerSecond);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

MonotonicClock& monotonic_clock() noexcept {
  static MonotonicClock clock;
  return clock;
}

Nanos SimClock::now() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return now_;
}

void SimClock::sleep_until(Nanos t) noexcept {
  std::unique_lock<std::mutex> lock(mutex_);
  if (shut_down_ || now_ >= t) return;
  const uint64_t interrupts = interrupts_;
  targets_.push_back(t);
  changed_.notify_all();  // drivers waiting in wait_blocked
  changed_.wait(lock, [&] { return shut_down_ || now_ >= t || interrupts_ != interrupts; });
  targets_.erase(std::find(targets_.begin(), targets_.end(), t));
  changed_.notify_all();
}

void SimClock::interrupt() noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  ++interrupts_;
  changed_.notify_all();
}

void SimClock::advance_to(Nanos t) noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  if (t > now_) now_ = t;
  changed_.notify_all();
}

void SimClock::shutdown() noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  shut_down_ = true;
  changed_.notify_all();
}

bool SimClock::is_shut_down() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return shut_down_;
}

std::size_t SimClock::blocked_locked() const noexcept {
  return static_cast<std::size_t>(std::count_if(targets_.begin(), targets_.end(), [&](Nanos t) { return t > now_; }));
}

std::size_t SimClock::blocked() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  return blocked_locked();
}

Nanos SimClock::next_wakeup() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  Nanos next = kNever;
  for (Nanos t : targets_) {
    if (t > now_) next = std::min(next, t);
  }
  return next;
}

bool SimClock::wait_blocked(std::size_t n, int64_t timeout_ms) const noexcept {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] { return blocked_locked() >= n; });
}

}  // namespace pp::rt
