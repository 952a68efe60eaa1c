// Health snapshots, their publisher task, and the text forms.
#include "rt/health.hpp"

#include <cstdio>

#include "rt/version.hpp"

namespace pp::rt {

namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;
}

msgs::ThreadHealth snapshot(const Task& task, Nanos stamp) noexcept {
  const TaskStats& s = task.stats();
  msgs::ThreadHealth h;
  h.header.stamp_ns = stamp;
  msgs::copy_text(h.name, task.spec().name.c_str());
  h.realtime = s.sched.load(kRelaxed) == SchedMode::fifo;
  h.cycles = s.cycles.load(kRelaxed);
  h.deadline_misses = s.deadline_misses.load(kRelaxed);
  h.skipped_cycles = s.skipped_cycles.load(kRelaxed);
  h.wakeup_p50_ns = s.wakeup.percentile(50);
  h.wakeup_p99_ns = s.wakeup.percentile(99);
  h.wakeup_max_ns = s.wakeup.max();
  h.exec_p50_ns = s.exec.percentile(50);
  h.exec_p99_ns = s.exec.percentile(99);
  h.exec_max_ns = s.exec.max();
  return h;
}

HealthPublisher::HealthPublisher(Bus& bus, TaskSpec spec, std::vector<const Task*> watched)
    : Task(std::move(spec)), pub_(bus, topics::kHealth), watched_(std::move(watched)) {
  bool self = false;
  for (const Task* t : watched_) self = self || t == this;
  if (!self) watched_.push_back(this);
}

void HealthPublisher::step(Nanos now) noexcept {
  for (const Task* t : watched_) {
    pub_.publish_in_place([&](msgs::ThreadHealth& h) { h = snapshot(*t, now); });
  }
}

void print_health_table(std::ostream& out, const std::vector<const Task*>& tasks, bool degraded) {
  char line[256];
  out << "health (" << version_line() << "; "
      << (degraded ? "DEGRADED: no real-time scheduling" : "scheduling as requested") << "; times in microseconds)\n";
  std::snprintf(line, sizeof line, "%-16s %4s %-8s %9s %6s %7s %7s %8s %8s %8s %8s %8s %8s\n", "task", "prio", "sched",
                "cycles", "misses", "skipped", "refused", "wake50", "wake99", "wakemax", "exec50", "exec99", "execmax");
  out << line;
  for (const Task* t : tasks) {
    const msgs::ThreadHealth h = snapshot(*t, 0);
    std::snprintf(line, sizeof line, "%-16.16s %4d %-8s %9llu %6llu %7llu %7llu %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f\n",
                  h.name, t->spec().priority, to_string(t->stats().sched.load(kRelaxed)),
                  static_cast<unsigned long long>(h.cycles), static_cast<unsigned long long>(h.deadline_misses),
                  static_cast<unsigned long long>(h.skipped_cycles),
                  static_cast<unsigned long long>(t->stats().refused.load(kRelaxed)), to_micros(h.wakeup_p50_ns),
                  to_micros(h.wakeup_p99_ns), to_micros(h.wakeup_max_ns), to_micros(h.exec_p50_ns),
                  to_micros(h.exec_p99_ns), to_micros(h.exec_max_ns));
    out << line;
  }
}

std::string health_line(const std::vector<const Task*>& tasks, Nanos now, bool degraded) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "t=%.1fs%s", to_seconds(now), degraded ? " DEGRADED" : "");
  std::string line = buf;
  for (const Task* t : tasks) {
    const TaskStats& s = t->stats();
    std::snprintf(buf, sizeof buf, " | %s %llu cyc %llu miss %llu skip exec99 %.0fus", t->spec().name.c_str(),
                  static_cast<unsigned long long>(s.cycles.load(kRelaxed)),
                  static_cast<unsigned long long>(s.deadline_misses.load(kRelaxed)),
                  static_cast<unsigned long long>(s.skipped_cycles.load(kRelaxed)), to_micros(s.exec.percentile(99)));
    line += buf;
  }
  return line;
}

}  // namespace pp::rt
