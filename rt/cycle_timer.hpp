// The release/deadline/skip arithmetic of one cyclic task, kept apart from threads and clocks so it
// can be tested with plain numbers. Releases lie on a fixed grid t0 + k * period. An overrun skips
// the releases that passed while the cycle ran (counted), it never runs a burst to catch up.
// A timer whose period is a fallback (an input-driven task) restarts its grid after every event
// cycle: the next release is one period after the event, so the timer runs only when the input
// did not come for a whole period.
#pragma once

#include <cstdint>

#include "rt/clock.hpp"

namespace pp::rt {

enum class CycleKind : uint8_t { timer, event };

struct Cycle {
  CycleKind kind = CycleKind::timer;
  Nanos release = 0;  // scheduled start: the grid time (timer) or the wake-up time (event)
  Nanos start = 0;
};

struct CycleOutcome {
  bool deadline_missed = false;  // end > release + deadline
  uint64_t skipped = 0;          // releases dropped because the cycle ran past them
  Nanos wakeup_latency = 0;      // start - release (0 for event cycles)
};

class CycleTimer {
 public:
  CycleTimer(Nanos period, Nanos deadline, bool period_is_fallback = false) noexcept
      : period_(period), deadline_(deadline), fallback_(period_is_fallback) {}

  // The first release.
  void start(Nanos first_release) noexcept { next_release_ = first_release; }
  Nanos next_release() const noexcept { return next_release_; }
  bool due(Nanos now) const noexcept { return now >= next_release_; }
  Nanos period() const noexcept { return period_; }
  Nanos deadline() const noexcept { return deadline_; }
  bool period_is_fallback() const noexcept { return fallback_; }

  // A cycle starting at `now`: a timer cycle if a release is due, else an event cycle (a trigger
  // woke the task between releases; its deadline counts from now).
  Cycle begin(Nanos now) const noexcept {
    if (due(now)) return {CycleKind::timer, next_release_, now};
    return {CycleKind::event, now, now};
  }

  // Ends the cycle at `end`. After a timer cycle the next release is the first grid time after the
  // one just served that is not before `end`.
  CycleOutcome end(const Cycle& c, Nanos end) noexcept {
    CycleOutcome out;
    out.deadline_missed = end > c.release + deadline_;
    if (c.kind != CycleKind::timer) {
      if (fallback_ && c.start + period_ > next_release_) next_release_ = c.start + period_;
      return out;
    }
    out.wakeup_latency = c.start - c.release;
    Nanos next = c.release + period_;
    if (end > next) {
      const Nanos behind = end - next;
      const Nanos missed = (behind + period_ - 1) / period_;  // releases in (c.release, end)
      out.skipped = static_cast<uint64_t>(missed);
      next += missed * period_;
    }
    next_release_ = next;
    return out;
  }

 private:
  Nanos period_;
  Nanos deadline_;
  bool fallback_;
  Nanos next_release_ = 0;
};

}  // namespace pp::rt
