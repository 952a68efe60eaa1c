// No real-time loop of the pipeline allocates: the hospital demo runs in real time (each task on its
// own thread, named after it), and after a start-up second every heap allocation is charged to the
// thread that made it. Sensing, localization, obstacles, control and the safety monitor must make
// none while the robot localizes, plans and drives. Real time, so it can only say what happened in
// the cycles that ran; the test checks that each of the five ran many of them.
#include <sys/prctl.h>

#include <array>
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include "../support/shipped_scenario.hpp"
#include "system/system.hpp"

namespace {

constexpr std::array<const char*, 5> kWatched = {"sensing", "localization", "obstacles", "control", "safety"};
std::atomic<bool> g_counting{false};
std::array<std::atomic<long>, kWatched.size()> g_allocations{};

// The calling thread's name, without allocating (prctl copies it into a 16-byte buffer).
void count_allocation() noexcept {
  if (!g_counting.load(std::memory_order_relaxed)) return;
  char name[16] = {};
  prctl(PR_GET_NAME, name, 0, 0, 0);
  for (std::size_t i = 0; i < kWatched.size(); ++i) {
    if (std::strcmp(name, kWatched[i]) == 0) g_allocations[i].fetch_add(1, std::memory_order_relaxed);
  }
}

void* allocate(std::size_t n) {
  count_allocation();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  count_allocation();
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  count_allocation();
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace pp;

TEST_CASE("no allocation in the cycles of sensing, localization, obstacles, control and safety", "[alloc][realtime]") {
  const test::Loaded loaded = test::load_shipped("hospital_demo.yaml");
  system::RunOptions options;
  options.clocking = system::Clocking::realtime;
  options.quiet = true;
  constexpr double kStartUp = 1.0, kEnd = 12.0;
  options.on_watch = [](double t) {
    if (t >= kStartUp) g_counting = true;
    if (t >= kEnd) system::interrupt();
  };
  std::array<uint64_t, kWatched.size()> input_cycles{};
  options.on_stopped = [&](const std::vector<const rt::Task*>& tasks) {
    g_counting = false;
    for (const rt::Task* t : tasks) {
      for (std::size_t i = 0; i < kWatched.size(); ++i) {
        if (t->spec().name == kWatched[i]) input_cycles[i] = t->stats().input_exec.count();
      }
    }
  };
  auto report = system::run_scenario(test::bus(), loaded.scenario, loaded.map, system::Parameters{}, options);
  g_counting = false;
  INFO(report.error());
  REQUIRE(report.ok());
  for (std::size_t i = 0; i < kWatched.size(); ++i) {
    INFO(kWatched[i] << ": " << input_cycles[i] << " cycles with input");
    CHECK(input_cycles[i] > 100);  // 11 s of 30 Hz scans, and more
    CHECK(g_allocations[i].load() == 0);
  }
}
