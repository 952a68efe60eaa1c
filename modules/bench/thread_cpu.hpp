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

struct Timing {
  std::vector<double> wall_us, cpu_us;
  void reserve(std::size_t n) {
    wall_us.reserve(n);
    cpu_us.reserve(n);
  }
  template <typename F>
  void measure(F&& f) {
    const double c = thread_cpu_us();
    const auto a = std::chrono::steady_clock::now();
    f();
    wall_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - a).count());
    cpu_us.push_back(thread_cpu_us() - c);
  }
};

}  // namespace pp::bench
