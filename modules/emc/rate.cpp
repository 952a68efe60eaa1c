// emc::Rate on absolute CLOCK_MONOTONIC deadlines.
#include "emc/rate.h"

#include <time.h>

#include <cerrno>
#include <cmath>

#include "emc/stop_signal.hpp"

namespace emc {
namespace {

long long monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}

}  // namespace

Rate::Rate(double frequency)
    : period_ns_(std::isfinite(frequency) && frequency > 0.0 ? std::llround(1e9 / frequency) : 0),
      next_ns_(monotonic_ns() + period_ns_) {}

void Rate::sleep() {
  if (period_ns_ <= 0) return;
  const long long target = next_ns_;
  next_ns_ += period_ns_;
  const long long now = monotonic_ns();
  if (target <= now) {
    if (now - target > period_ns_) next_ns_ = now + period_ns_;  // far behind: no burst of loops
    return;
  }
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(target / 1'000'000'000LL);
  ts.tv_nsec = static_cast<long>(target % 1'000'000'000LL);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    if (pp::emc::stop_requested()) return;
  }
}

}  // namespace emc
