// Task bookkeeping and the one cycle runner both executors share, so their accounting is identical.
#include "rt/task.hpp"

#include "rt/bus.hpp"

namespace pp::rt {

const char* to_string(SchedMode mode) noexcept {
  switch (mode) {
    case SchedMode::not_started:
      return "-";
    case SchedMode::fifo:
      return "fifo";
    case SchedMode::other:
      return "other";
    case SchedMode::degraded:
      return "DEGRADED";
    case SchedMode::lockstep:
      return "lockstep";
  }
  return "?";
}

void TaskStats::record(const Cycle& cycle, const CycleOutcome& outcome, Nanos exec_ns, bool had_input) noexcept {
  constexpr auto kRelaxed = std::memory_order_relaxed;
  exec.record(exec_ns);
  if (had_input) input_exec.record(exec_ns);
  if (cycle.kind == CycleKind::timer) {
    wakeup.record(outcome.wakeup_latency);
    timer_cycles.fetch_add(1, kRelaxed);
  } else {
    event_cycles.fetch_add(1, kRelaxed);
  }
  if (outcome.deadline_missed) deadline_misses.fetch_add(1, kRelaxed);
  if (outcome.skipped != 0) skipped_cycles.fetch_add(outcome.skipped, kRelaxed);
  cycles.fetch_add(1, kRelaxed);
}

Task::Task(TaskSpec spec) : spec_(std::move(spec)) {}

Task::~Task() = default;

void Task::wake_on(SubscriberBase& s) { triggers_.push_back(&s); }

bool Task::triggered() const noexcept {
  for (const SubscriberBase* s : triggers_) {
    if (s->has_data()) return true;
  }
  return false;
}

void run_cycle(Task& task, CycleTimer& timer, const Clock& clock, Nanos start) noexcept {
  const Cycle cycle = timer.begin(start);
  task.stats().last_start.store(start, std::memory_order_relaxed);
  // A timer cycle can find input too (a release on the input's own grid): what counts for the
  // work per input is whether a sample was waiting, not what woke the task.
  const bool had_input = task.triggered();
  const Nanos t0 = monotonic_now();
  task.step(start);
  const Nanos exec_ns = monotonic_now() - t0;
  const CycleOutcome outcome = timer.end(cycle, clock.now());
  task.stats().record(cycle, outcome, exec_ns, had_input);
}

}  // namespace pp::rt
