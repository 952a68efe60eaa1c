// SCHED_FIFO and locked memory for a benchmark's own threads, with a graceful fallback: a refused
// request leaves the thread on SCHED_OTHER and the caller says so in its output.
#pragma once

#include <string>

namespace pp::bench {

// SCHED_FIFO at `priority` for the calling thread; false (and SCHED_OTHER) if refused.
bool make_thread_realtime(int priority) noexcept;
// mlockall(MCL_CURRENT | MCL_FUTURE) once per process; false if refused.
bool lock_memory() noexcept;
// SCHED_FIFO for the calling thread while in scope (when asked); the previous policy afterwards.
class ScopedRealtime {
 public:
  ScopedRealtime(bool asked, int priority) noexcept;
  ~ScopedRealtime();
  ScopedRealtime(const ScopedRealtime&) = delete;
  ScopedRealtime& operator=(const ScopedRealtime&) = delete;
  bool granted() const noexcept { return granted_; }

 private:
  int old_policy_ = 0;
  int old_priority_ = 0;
  bool granted_ = false;
};

// "SCHED_FIFO 80" or "SCHED_OTHER (SCHED_FIFO refused)" / "SCHED_OTHER (not asked)".
std::string sched_text(bool asked, bool granted, int priority);

}  // namespace pp::bench
