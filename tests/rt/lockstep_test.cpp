// LockstepExecutor without the bus: release order, priorities, repeated run_until, stop.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "rt/executor.hpp"

using namespace pp::rt;

namespace {
struct Trace {
  std::vector<std::pair<Nanos, std::string>> events;
  std::function<void(Nanos)> recorder(const std::string& name) {
    return [this, name](Nanos now) { events.emplace_back(now, name); };
  }
};

TaskSpec spec(const std::string& name, double period_ms, int priority) {
  return {name, from_millis(period_ms), from_millis(period_ms), priority};
}

constexpr Nanos ms(int v) { return v * kNanosPerMilli; }
}  // namespace

TEST_CASE("lockstep: due tasks run by priority, ties in add order", "[lockstep]") {
  SimClock clock(0);
  Trace trace;
  FunctionTask a(spec("a", 10, 10), trace.recorder("a"));
  FunctionTask b(spec("b", 20, 50), trace.recorder("b"));
  FunctionTask c(spec("c", 10, 50), trace.recorder("c"));
  LockstepExecutor ex(clock);
  ex.add(a);
  ex.add(b);
  ex.add(c);
  ex.run_until(ms(40));
  const std::vector<std::pair<Nanos, std::string>> expected = {
      {ms(0), "b"},  {ms(0), "c"},  {ms(0), "a"},  {ms(10), "c"}, {ms(10), "a"}, {ms(20), "b"}, {ms(20), "c"},
      {ms(20), "a"}, {ms(30), "c"}, {ms(30), "a"}, {ms(40), "b"}, {ms(40), "c"}, {ms(40), "a"}};
  CHECK(trace.events == expected);
  CHECK(clock.now() == ms(40));
  CHECK(a.stats().cycles == 5);
  CHECK(b.stats().cycles == 3);
  CHECK(a.stats().timer_cycles == 5);
  CHECK(a.stats().wakeup.max() == 0);
  CHECK(a.stats().wakeup.count() == 5);
  CHECK(a.stats().exec.count() == 5);
  CHECK(a.stats().deadline_misses == 0);
  CHECK(a.stats().skipped_cycles == 0);
  CHECK(a.stats().sched.load() == SchedMode::lockstep);

  // Continues where it stopped; the clock ends at t_end even between releases.
  trace.events.clear();
  ex.run_until(ms(45));
  CHECK(trace.events.empty());
  CHECK(clock.now() == ms(45));
  ex.run_until(ms(50));
  const std::vector<std::pair<Nanos, std::string>> next = {{ms(50), "c"}, {ms(50), "a"}};
  CHECK(trace.events == next);
}

TEST_CASE("lockstep: first releases at the clock's time on the first run", "[lockstep]") {
  SimClock clock(ms(1000));
  Trace trace;
  FunctionTask a(spec("a", 100, 1), trace.recorder("a"));
  LockstepExecutor ex(clock);
  ex.add(a);
  ex.run_until(ms(1250));
  const std::vector<std::pair<Nanos, std::string>> expected = {{ms(1000), "a"}, {ms(1100), "a"}, {ms(1200), "a"}};
  CHECK(trace.events == expected);
  CHECK(clock.now() == ms(1250));
}

TEST_CASE("lockstep: run() returns after request_stop from a task", "[lockstep]") {
  SimClock clock;
  LockstepExecutor ex(clock);
  int cycles = 0;
  FunctionTask t(spec("stopper", 1, 1), [&](Nanos) {
    if (++cycles == 1000) ex.request_stop();
  });
  ex.add(t);
  ex.run();
  CHECK(cycles == 1000);
  CHECK(clock.now() == ms(999));
  CHECK(&ex.clock() == &clock);
  REQUIRE(ex.tasks().size() == 1);
}
