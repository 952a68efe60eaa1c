// Tells systemd how the service is doing (sd_notify): READY=1 once every task has run, WATCHDOG=1
// only while every task keeps cycling, STATUS= lines, STOPPING=1. Outside a systemd service
// (NOTIFY_SOCKET unset) every call does nothing, so the same binary runs by hand and as a unit.
#pragma once

#include <string>
#include <vector>

#include "rt/task.hpp"

namespace pp::rt {

// True when started by systemd with Type=notify (NOTIFY_SOCKET is set).
bool service_notify_enabled() noexcept;
void notify_ready() noexcept;
void notify_stopping() noexcept;
void notify_status(const std::string& status) noexcept;

// Decides whether the process deserves a WATCHDOG=1: every task must have started a cycle within
// `grace` plus two of its periods (a stalled or dead thread stops the pings and systemd restarts
// the service after WatchdogSec). Looked at from the main thread; reads only the tasks' atomics.
class TaskLiveness {
 public:
  TaskLiveness(std::vector<const Task*> tasks, Nanos grace);
  // Every task has completed at least one cycle.
  bool all_started() const noexcept;
  // Every task started a cycle recently enough at `now` (the executor's clock). Names the first
  // late task in `late` when not.
  bool all_alive(Nanos now, std::string* late = nullptr) const;

 private:
  std::vector<const Task*> tasks_;
  Nanos grace_;
};

// Sends WATCHDOG=1 when liveness.all_alive(now); returns whether it did.
bool notify_watchdog_if_alive(const TaskLiveness& liveness, Nanos now) noexcept;

}  // namespace pp::rt
