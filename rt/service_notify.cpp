// sd_notify from libsystemd; the liveness rule is the same one the safety monitor applies to
// heartbeats, but seen from inside the process (the tasks' own cycle stamps).
#include "rt/service_notify.hpp"

#include <systemd/sd-daemon.h>

#include <cstdlib>

namespace pp::rt {

bool service_notify_enabled() noexcept { return std::getenv("NOTIFY_SOCKET") != nullptr; }

void notify_ready() noexcept { sd_notify(0, "READY=1"); }

void notify_stopping() noexcept { sd_notify(0, "STOPPING=1"); }

void notify_status(const std::string& status) noexcept {
  if (!service_notify_enabled()) return;
  sd_notifyf(0, "STATUS=%s", status.c_str());
}

TaskLiveness::TaskLiveness(std::vector<const Task*> tasks, Nanos grace) : tasks_(std::move(tasks)), grace_(grace) {}

bool TaskLiveness::all_started() const noexcept {
  for (const Task* t : tasks_) {
    if (t->stats().cycles.load(std::memory_order_relaxed) == 0) return false;
  }
  return true;
}

bool TaskLiveness::all_alive(Nanos now, std::string* late) const {
  for (const Task* t : tasks_) {
    const Nanos last = t->stats().last_start.load(std::memory_order_relaxed);
    const bool started = t->stats().cycles.load(std::memory_order_relaxed) > 0;
    if (!started || now - last > grace_ + 2 * t->spec().period) {
      if (late != nullptr) *late = t->spec().name;
      return false;
    }
  }
  return true;
}

bool notify_watchdog_if_alive(const TaskLiveness& liveness, Nanos now) noexcept {
  if (!liveness.all_alive(now)) return false;
  sd_notify(0, "WATCHDOG=1");
  return true;
}

}  // namespace pp::rt
