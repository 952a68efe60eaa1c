// RealtimeExecutor: a periodic thread on a simulated clock driven by the test (deterministic timing,
// miss and skip counting), and the SCHED_FIFO / mlockall fallback path.
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <thread>
#include <vector>

#include "rt/executor.hpp"
#include "rt/health.hpp"

using namespace pp::rt;

namespace {
constexpr Nanos ms(int v) { return v * kNanosPerMilli; }

// Moves simulated time to the next instant any thread sleeps towards, as long as it is <= t_end.
// Deterministic: time only moves while every thread of interest is blocked.
void drive(SimClock& clock, Nanos t_end) {
  while (true) {
    REQUIRE(clock.wait_blocked(1));
    const Nanos next = clock.next_wakeup();
    if (next > t_end) return;
    clock.advance_to(next);
  }
}

bool wait_for(const std::function<bool()>& condition) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}
}  // namespace

TEST_CASE("realtime executor: periodic thread on a simulated clock counts misses and skips", "[realtime_executor]") {
  SimClock clock(0);
  RtPolicy policy;
  policy.realtime = false;
  std::vector<std::string> warnings;
  policy.warn = [&](const std::string& w) { warnings.push_back(w); };
  RealtimeExecutor ex(policy, clock);

  // Cycle 2 works 7 ms (deadline 4 ms: a miss), cycle 4 works 25 ms (a miss, releases at 50 and 60
  // skipped). Work is simulated by sleeping on the simulated clock.
  std::vector<Nanos> starts;
  FunctionTask task({"periodic", ms(10), ms(4), 10}, [&](Nanos now) {
    const std::size_t i = starts.size();
    starts.push_back(now);
    if (i == 2) clock.sleep_until(now + ms(7));
    if (i == 4) clock.sleep_until(now + ms(25));
  });
  ex.add(task);
  std::thread runner([&] { ex.run(); });
  drive(clock, ms(100));
  ex.request_stop();
  runner.join();

  const std::vector<Nanos> expected = {ms(0), ms(10), ms(20), ms(30), ms(40), ms(70), ms(80), ms(90), ms(100)};
  CHECK(starts == expected);
  const TaskStats& s = task.stats();
  CHECK(s.cycles == 9);
  CHECK(s.timer_cycles == 9);
  CHECK(s.deadline_misses == 2);
  CHECK(s.skipped_cycles == 2);
  CHECK(s.wakeup.max() == 0);  // simulated time does not move while the thread wakes
  CHECK(s.sched.load() == SchedMode::other);
  CHECK_FALSE(ex.degraded());
  CHECK(warnings.empty());
}

TEST_CASE("realtime executor: a SCHED_FIFO thread failing for another reason is degraded and said",
          "[realtime_executor]") {
  RtPolicy policy;
  policy.lock_memory = false;
  policy.simulate_fifo_error = EAGAIN;  // the first task's thread, as if out of threads
  std::vector<std::string> warnings;
  policy.warn = [&](const std::string& w) { warnings.push_back(w); };
  RealtimeExecutor ex(policy);
  FunctionTask a({"first", ms(1), ms(1), 80}, [](Nanos) {});
  ex.add(a);
  std::thread runner([&] { ex.run(); });
  REQUIRE(wait_for([&] { return a.stats().cycles >= 3; }));
  ex.request_stop();
  runner.join();
  CHECK(ex.degraded());
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0],
             Catch::Contains("task 'first'") && Catch::Contains(std::strerror(EAGAIN)) && Catch::Contains("degraded"));
  CHECK(a.stats().sched.load() == SchedMode::degraded);
}

TEST_CASE("realtime executor: without permission it warns once, runs SCHED_OTHER, is degraded", "[realtime_executor]") {
  RtPolicy policy;
  policy.simulate_no_permission = true;  // as an unprivileged user would see: EPERM
  std::vector<std::string> warnings;
  policy.warn = [&](const std::string& w) { warnings.push_back(w); };
  RealtimeExecutor ex(policy);

  std::atomic<int> policy_a{-1}, policy_b{-1};
  FunctionTask a({"fast", ms(1), ms(1), 80}, [&](Nanos) {
    int p;
    sched_param sp{};
    pthread_getschedparam(pthread_self(), &p, &sp);
    policy_a = p;
  });
  FunctionTask b({"slow", ms(2), ms(2), 60}, [&](Nanos) {
    int p;
    sched_param sp{};
    pthread_getschedparam(pthread_self(), &p, &sp);
    policy_b = p;
  });
  ex.add(a);
  ex.add(b);
  std::thread runner([&] { ex.run(); });
  REQUIRE(wait_for([&] { return a.stats().cycles >= 3 && b.stats().cycles >= 3; }));
  ex.request_stop();
  runner.join();

  CHECK(ex.degraded());
  CHECK(ex.warnings() == 1);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("SCHED_FIFO") && Catch::Contains("mlockall") && Catch::Contains("degraded"));
  CHECK(policy_a.load() == SCHED_OTHER);
  CHECK(policy_b.load() == SCHED_OTHER);
  CHECK(a.stats().sched.load() == SchedMode::degraded);
  CHECK(b.stats().sched.load() == SchedMode::degraded);
  CHECK_FALSE(snapshot(a, 0).realtime);

  std::ostringstream table;
  print_health_table(table, {&a, &b}, ex.degraded());
  CHECK_THAT(table.str(), Catch::Contains("DEGRADED"));
  CHECK_THAT(table.str(), Catch::Contains("fast"));
  CHECK_FALSE(ex.running());
}

TEST_CASE("realtime executor: SCHED_FIFO at the task priority where permitted", "[realtime_executor]") {
  RtPolicy policy;
  policy.lock_memory = false;
  std::vector<std::string> warnings;
  policy.warn = [&](const std::string& w) { warnings.push_back(w); };
  RealtimeExecutor ex(policy);
  cpu_set_t allowed;
  REQUIRE(sched_getaffinity(0, sizeof allowed, &allowed) == 0);
  int cpu = 0;
  while (!CPU_ISSET(cpu, &allowed)) ++cpu;
  std::atomic<int> seen_policy{-1}, seen_priority{-1};
  std::atomic<bool> pinned{false};
  FunctionTask a({"fifo", ms(1), ms(1), 42, cpu}, [&](Nanos) {
    int p;
    sched_param sp{};
    pthread_getschedparam(pthread_self(), &p, &sp);
    seen_policy = p;
    seen_priority = sp.sched_priority;
    cpu_set_t set;
    pthread_getaffinity_np(pthread_self(), sizeof set, &set);
    pinned = CPU_COUNT(&set) == 1 && CPU_ISSET(cpu, &set);
  });
  ex.add(a);
  std::thread runner([&] { ex.run(); });
  REQUIRE(wait_for([&] { return a.stats().cycles >= 3; }));
  ex.request_stop();
  runner.join();
  CHECK(pinned.load());
  if (ex.degraded()) {  // this machine does not grant SCHED_FIFO: the fallback must be complete
    CHECK(warnings.size() == 1);
    CHECK(seen_policy.load() == SCHED_OTHER);
    CHECK(a.stats().sched.load() == SchedMode::degraded);
  } else {
    CHECK(warnings.empty());
    CHECK(seen_policy.load() == SCHED_FIFO);
    CHECK(seen_priority.load() == 42);
    CHECK(a.stats().sched.load() == SchedMode::fifo);
    CHECK(snapshot(a, 0).realtime);
  }
}

TEST_CASE("realtime executor: a CPU that does not exist gives a warning, not a failure", "[realtime_executor]") {
  RtPolicy policy;
  policy.realtime = false;
  std::vector<std::string> warnings;
  policy.warn = [&](const std::string& w) { warnings.push_back(w); };
  RealtimeExecutor ex(policy);
  FunctionTask a({"pinned", ms(1), ms(1), 10, 1000}, [](Nanos) {});
  ex.add(a);
  std::thread runner([&] { ex.run(); });
  REQUIRE(wait_for([&] { return a.stats().cycles >= 2; }));
  ex.request_stop();
  runner.join();
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("CPU 1000 is not available"));
  CHECK_FALSE(ex.degraded());
}

TEST_CASE("realtime executor: request_stop before run returns at once", "[realtime_executor]") {
  RtPolicy policy;
  policy.realtime = false;
  RealtimeExecutor ex(policy);
  FunctionTask a({"never", ms(1), ms(1), 10}, [](Nanos) {});
  ex.add(a);
  ex.request_stop();
  ex.run();
  CHECK(a.stats().cycles == 0);
}
