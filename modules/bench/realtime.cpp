// pthread_setschedparam and mlockall, nothing more.
#include "bench/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <atomic>

namespace pp::bench {

bool make_thread_realtime(int priority) noexcept {
  sched_param p{};
  p.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
}

bool lock_memory() noexcept {
  static std::atomic<int> state{0};  // 0 not tried, 1 locked, 2 refused
  int s = state.load();
  if (s == 0) {
    s = mlockall(MCL_CURRENT | MCL_FUTURE) == 0 ? 1 : 2;
    state.store(s);
  }
  return s == 1;
}

ScopedRealtime::ScopedRealtime(bool asked, int priority) noexcept {
  if (!asked) return;
  sched_param old{};
  pthread_getschedparam(pthread_self(), &old_policy_, &old);
  old_priority_ = old.sched_priority;
  lock_memory();
  granted_ = make_thread_realtime(priority);
}

ScopedRealtime::~ScopedRealtime() {
  if (!granted_) return;
  sched_param old{};
  old.sched_priority = old_priority_;
  pthread_setschedparam(pthread_self(), old_policy_, &old);
}

std::string sched_text(bool asked, bool granted, int priority) {
  if (!asked) return "SCHED_OTHER (real time not asked)";
  if (!granted) return "SCHED_OTHER (SCHED_FIFO refused: fell back)";
  return "SCHED_FIFO " + std::to_string(priority);
}

}  // namespace pp::bench
