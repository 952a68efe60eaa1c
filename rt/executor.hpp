// Executors run Tasks. RealtimeExecutor: one POSIX thread per task (SCHED_FIFO, affinity, stack,
// mlockall), degrading to SCHED_OTHER with one warning where that is not permitted.
// LockstepExecutor: every task in one thread on a SimClock, deterministic and as fast as the CPU
// allows. Both keep the same per-task statistics (run_cycle in task.hpp).
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "rt/clock.hpp"
#include "rt/cpu_dma_latency.hpp"
#include "rt/task.hpp"

namespace pp::rt {

class Executor {
 public:
  virtual ~Executor() = default;
  // Before run().
  virtual void add(Task& task) = 0;
  // Runs the tasks; blocks until request_stop().
  virtual void run() = 0;
  // Any thread (not a signal handler: set a flag there and call this from a normal thread).
  virtual void request_stop() noexcept = 0;
  virtual Clock& clock() = 0;
  const std::vector<Task*>& tasks() const noexcept { return tasks_; }

 protected:
  std::vector<Task*> tasks_;
};

struct RtPolicy {
  bool realtime = true;     // SCHED_FIFO at each task's priority; false: SCHED_OTHER, no warning
  bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE) once per process (with realtime)
  // Test hooks: act as if sched_setscheduler/pthread_create(SCHED_FIFO) and mlockall said EPERM;
  // act as if creating a SCHED_FIFO thread failed with this errno (0: no) for one task.
  bool simulate_no_permission = false;
  int simulate_fifo_error = 0;
  // Receives the (single) degradation warning and other start-up warnings; default: stderr.
  std::function<void(const std::string&)> warn;
  // With realtime: /dev/cpu_dma_latency held at this many us while run() runs (0: no deep idle
  // states, as cyclictest); -1: not asked. Where it cannot be opened the run goes on, logged.
  // Last, so the positional initializers of the fields above keep their meaning.
  int cpu_dma_latency_us = 0;
};

class RealtimeExecutor final : public Executor {
 public:
  // With a SimClock, periodic tasks sleep on simulated time (a test driver advances it) and
  // triggered tasks poll their WaitSet every millisecond of real time.
  explicit RealtimeExecutor(RtPolicy policy = {}, Clock& clock = monotonic_clock());
  ~RealtimeExecutor() override;

  void add(Task& task) override;
  void run() override;
  void request_stop() noexcept override;
  Clock& clock() override { return clock_; }

  // Real-time scheduling or memory locking was asked for and refused.
  bool degraded() const noexcept { return degraded_.load(); }
  // Warnings given (the degradation warning counts once however many threads were refused).
  std::size_t warnings() const noexcept { return warnings_.load(); }
  bool running() const noexcept { return running_.load(); }
  // Whether /dev/cpu_dma_latency was held during run() (RtPolicy::cpu_dma_latency_us).
  bool cpu_dma_latency_held() const noexcept { return dma_held_.load(); }

 private:
  struct Worker;
  void warn(const std::string& text);
  void thread_main(Worker& w) noexcept;
  bool sleep_to(Nanos t) noexcept;
  int create_thread(Worker& w, bool fifo);
  // Creates every task's thread (SCHED_FIFO, else SCHED_OTHER); what was refused, for the warning.
  std::string start_threads();
  // Waits until every started thread is ready, then fixes the first release and lets them run.
  void release_threads();

  RtPolicy policy_;
  Clock& clock_;
  std::vector<std::unique_ptr<Worker>> workers_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> running_{false};
  std::atomic<bool> degraded_{false};
  std::atomic<bool> dma_held_{false};
  std::atomic<std::size_t> warnings_{0};
  std::mutex mutex_;
  std::condition_variable stopped_;
  // The start gate: every thread sets itself up (its WaitSet is a request to RouDi, slow under
  // load), then waits; the first release is fixed only when all are ready, so no task's first
  // cycle is late for its own start-up.
  std::condition_variable start_;
  std::size_t ready_ = 0;
  bool released_ = false;
  Nanos t0_ = 0;
};

class LockstepExecutor final : public Executor {
 public:
  explicit LockstepExecutor(SimClock& clock) : clock_(clock) {}

  void add(Task& task) override;
  // Runs until request_stop() (from a task or another thread).
  void run() override;
  // Runs every release up to and including t_end, then leaves the clock at t_end. May be called
  // repeatedly; the first call fixes the first release of every task at the clock's time then.
  void run_until(Nanos t_end);
  void request_stop() noexcept override {
    stop_.store(true);
    clock_.interrupt();
  }
  Clock& clock() override { return clock_; }
  SimClock& sim_clock() noexcept { return clock_; }

  // Times a triggered task still found data after kMaxRunsPerInstant event runs at one instant
  // (a task that never takes its trigger's samples); it then waits for the next instant.
  uint64_t livelocks() const noexcept { return livelocks_; }
  static constexpr int kMaxRunsPerInstant = 10'000;

 private:
  void start_timers();
  void run_instant(Nanos t);

  SimClock& clock_;
  std::vector<CycleTimer> timers_;  // parallel to tasks_
  std::vector<std::size_t> order_;  // task indices, highest priority first, ties in add order
  std::vector<int> event_runs_;     // per task, at the current instant
  bool started_ = false;
  std::atomic<bool> stop_{false};
  uint64_t livelocks_ = 0;
};

}  // namespace pp::rt
