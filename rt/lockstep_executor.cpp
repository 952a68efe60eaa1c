// Deterministic execution on simulated time: one thread, fixed-priority order, no wall clock in
// any scheduling decision, so the same inputs give the same message sequence.
#include <algorithm>

#include "rt/executor.hpp"
#include "rt/log.hpp"

namespace pp::rt {

void LockstepExecutor::add(Task& task) {
  tasks_.push_back(&task);
  timers_.emplace_back(task.spec().period, task.spec().deadline, task.spec().period_is_fallback);
  event_runs_.push_back(0);
  if (started_) {
    timers_.back().start(clock_.now());
    start_timers();
  }
}

void LockstepExecutor::start_timers() {
  if (!started_) {
    const Nanos t0 = clock_.now();
    for (CycleTimer& t : timers_) t.start(t0);
    started_ = true;
  }
  order_.resize(tasks_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return tasks_[a]->spec().priority > tasks_[b]->spec().priority;
  });
  for (Task* t : tasks_) t->stats().sched.store(SchedMode::lockstep);
}

// Runs, highest priority first, whatever is ready at t: tasks whose release is due and triggered
// tasks with a sample waiting; re-evaluated after every cycle, so a sample published at t wakes its
// reader at t (before lower-priority work), as a fixed-priority scheduler would.
void LockstepExecutor::run_instant(Nanos t) {
  std::fill(event_runs_.begin(), event_runs_.end(), 0);
  while (!stop_.load(std::memory_order_relaxed)) {
    std::size_t pick = tasks_.size();
    for (std::size_t i : order_) {
      const bool due = timers_[i].due(t);
      const bool event = !due && event_runs_[i] < kMaxRunsPerInstant && tasks_[i]->triggered();
      if (due || event) {
        pick = i;
        break;
      }
    }
    if (pick == tasks_.size()) return;
    if (!timers_[pick].due(t) && ++event_runs_[pick] == kMaxRunsPerInstant) {
      ++livelocks_;
      log_warn("lockstep: task '%s' keeps finding trigger data without taking it", tasks_[pick]->spec().name.c_str());
    }
    run_cycle(*tasks_[pick], timers_[pick], clock_, t);
  }
}

void LockstepExecutor::run_until(Nanos t_end) {
  start_timers();
  while (!stop_.load(std::memory_order_relaxed)) {
    Nanos next = kNever;
    for (const CycleTimer& timer : timers_) next = std::min(next, timer.next_release());
    if (next > t_end || next == kNever) break;
    clock_.advance_to(next);
    run_instant(clock_.now());
  }
  if (stop_.load() || t_end >= kNever) return;
  clock_.advance_to(t_end);
  run_instant(clock_.now());  // samples that came from outside the executor
}

void LockstepExecutor::run() {
  if (tasks_.empty()) {
    while (!stop_.load()) clock_.sleep_until(kNever);  // returns on interrupt()/shutdown()
    return;
  }
  run_until(kNever);
}

}  // namespace pp::rt
