// Health: each task's statistics as a msgs::ThreadHealth (the heartbeat the safety monitor
// watches), a 1 Hz task publishing them on topics::kHealth, and the compact table picopilot
// prints on request and at exit.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "msgs/thread_health.hpp"
#include "rt/bus.hpp"
#include "rt/task.hpp"

namespace pp::rt {

// The task's statistics now, stamped `stamp`. Wait-free; callable from any thread.
msgs::ThreadHealth snapshot(const Task& task, Nanos stamp) noexcept;

// Publishes one ThreadHealth per watched task (itself included) every cycle on topics::kHealth.
class HealthPublisher final : public Task {
 public:
  HealthPublisher(Bus& bus, TaskSpec spec, std::vector<const Task*> watched);
  void step(Nanos now) noexcept override;

 private:
  Publisher<msgs::ThreadHealth> pub_;
  std::vector<const Task*> watched_;
};

// name, prio, sched, cycles, misses, skipped, wake p50/p99/max, exec p50/p99/max (microseconds).
// The header line names the version (version_line()) and `degraded`, the executor's state.
void print_health_table(std::ostream& out, const std::vector<const Task*>& tasks, bool degraded);
// One line: time, and per task cycles/misses/skips and exec p99, for a periodic status print.
std::string health_line(const std::vector<const Task*>& tasks, Nanos now, bool degraded);

}  // namespace pp::rt
