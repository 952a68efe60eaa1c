// Wall and thread-CPU stopwatch for the compute benchmarks: on a shared machine the wall-clock
// tail is mostly preemption, the CPU time is the work.
#pragma once

#include <time.h>

#include <chrono>
#include <vector>

namespace pp::bench {

inline double thread_cpu_us() noexcept {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

// A CPU-bound SCHED_FIFO thread is throttled by the kernel once it used
// /proc/sys/kernel/sched_rt_runtime_us (950 ms) of a 1 s period, and then stalls for the rest of
// it, a 50 ms "latency" that is not the code's. Called between measurements, this sleeps 30 ms
// every 300 ms so the benchmarks never reach the throttle.
inline void rest_if_due() noexcept {
  thread_local auto last = std::chrono::steady_clock::now();
  const auto now = std::chrono::steady_clock::now();
  if (now - last < std::chrono::milliseconds(300)) return;
  timespec pause{0, 30'000'000};
  nanosleep(&pause, nullptr);
  last = std::chrono::steady_clock::now();
}

struct Timing {
  std::vector<double> wall_us, cpu_us;
  void reserve(std::size_t n) {
    wall_us.reserve(n);
    cpu_us.reserve(n);
  }
  template <typename F>
  void measure(F&& f) {
    rest_if_due();
    const double c = thread_cpu_us();
    const auto a = std::chrono::steady_clock::now();
    f();
    wall_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - a).count());
    cpu_us.push_back(thread_cpu_us() - c);
  }
};

}  // namespace pp::bench
