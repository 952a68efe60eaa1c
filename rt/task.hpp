// A Task is one cyclic unit of work (a node's loop body) with its timing contract, its event
// triggers and its statistics. Executors decide on which thread and clock it runs.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "rt/clock.hpp"
#include "rt/cycle_timer.hpp"
#include "rt/histogram.hpp"

namespace pp::rt {

class SubscriberBase;

struct TaskSpec {
  std::string name;
  Nanos period = 0;    // > 0
  Nanos deadline = 0;  // > 0, relative to the release
  int priority = 1;    // SCHED_FIFO priority 1..99; higher runs first
  int cpu = -1;        // CPU affinity; -1: any
  std::size_t stack_bytes = 256 * 1024;
  // Input-driven: the task runs when a trigger's sample arrives, and the period is only its
  // deadline fallback (a timer cycle comes one period after the last event cycle, when the input
  // is late). false: a fixed grid of releases, besides the events (the safety monitor's own period).
  bool period_is_fallback = false;
};

// How a task's thread is scheduled, as the executor found it.
enum class SchedMode : uint8_t {
  not_started,
  fifo,      // SCHED_FIFO at the task priority
  other,     // SCHED_OTHER because the policy asked for it
  degraded,  // SCHED_OTHER because SCHED_FIFO (or mlockall) was refused
  lockstep,  // one thread on the simulated clock
};
const char* to_string(SchedMode mode) noexcept;

// Counters are atomics written by the task's thread and read by the health thread.
struct TaskStats {
  Histogram wakeup;      // timer cycles: start - release
  Histogram exec;        // every cycle: end - start, measured on the monotonic clock
  Histogram input_exec;  // cycles that began with a trigger's sample waiting: the work per input
  std::atomic<uint64_t> cycles{0};
  std::atomic<uint64_t> timer_cycles{0};
  std::atomic<uint64_t> event_cycles{0};
  std::atomic<uint64_t> deadline_misses{0};
  std::atomic<uint64_t> skipped_cycles{0};
  std::atomic<uint64_t> refused{0};  // samples refused: from a publisher this task does not obey
  std::atomic<Nanos> last_start{0};  // executor clock; the heartbeat
  std::atomic<SchedMode> sched{SchedMode::not_started};

  void record(const Cycle& cycle, const CycleOutcome& outcome, Nanos exec_ns, bool had_input) noexcept;
};

class Task {
 public:
  explicit Task(TaskSpec spec);
  virtual ~Task();
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const TaskSpec& spec() const noexcept { return spec_; }
  // One cycle. `now` is the executor's clock at the start of the cycle.
  virtual void step(Nanos now) noexcept = 0;

  // Runs the task also whenever s receives a sample (besides once per period). Call before the
  // executor runs.
  void wake_on(SubscriberBase& s);
  // Makes the period a fallback (TaskSpec::period_is_fallback). Call before the executor runs.
  void period_as_fallback() noexcept { spec_.period_is_fallback = true; }
  const std::vector<SubscriberBase*>& triggers() const noexcept { return triggers_; }
  // True if any trigger has a sample waiting.
  bool triggered() const noexcept;

  TaskStats& stats() noexcept { return stats_; }
  const TaskStats& stats() const noexcept { return stats_; }

 private:
  TaskSpec spec_;
  std::vector<SubscriberBase*> triggers_;
  TaskStats stats_;
};

// A task whose step is a function: for tests, demos and small glue.
class FunctionTask final : public Task {
 public:
  FunctionTask(TaskSpec spec, std::function<void(Nanos)> body) : Task(std::move(spec)), body_(std::move(body)) {}
  void step(Nanos now) noexcept override { body_(now); }

 private:
  std::function<void(Nanos)> body_;
};

// Runs one cycle of `task` that started at `start` (executor clock): calls step, measures the
// execution time on the monotonic clock, and records the outcome. `timer` tracks the releases;
// deadlines and skips are judged on `clock` (the executor's, real or simulated).
void run_cycle(Task& task, CycleTimer& timer, const Clock& clock, Nanos start) noexcept;

}  // namespace pp::rt
