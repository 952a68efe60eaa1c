// Reads the "threads" section.
#include "config/thread_params.hpp"

#include <cstdio>
#include <thread>

namespace pp::config {

int max_cpu_index() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 0 : static_cast<int>(n) - 1;
}

void read_section(Node& n, ThreadParams& p) {
  n.number("period_ms", p.period_ms, 0.1, 60'000.0);
  n.number("deadline_ms", p.deadline_ms, 0.01, 60'000.0);
  n.integer("priority", p.priority, 1, 99);
  n.integer("cpu", p.cpu, -1, max_cpu_index());
  p.stack_kb = static_cast<int>(n.integer_or("stack_kb", p.stack_kb, 64, 65536));
  if (n.ok() && p.deadline_ms > p.period_ms) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.10g", p.period_ms);
    n.fail("deadline_ms", "must not exceed " + n.key_path("period_ms") + " (" + buf + ")");
  }
}

ThreadsConfig::ThreadsConfig(const std::vector<std::string>& names) {
  for (const auto& name : names) tasks.emplace_back(name, ThreadParams{});
}

const ThreadParams* ThreadsConfig::find(const std::string& name) const {
  for (const auto& [task, params] : tasks) {
    if (task == name) return &params;
  }
  return nullptr;
}

void read_section(Node& n, ThreadsConfig& threads) {
  for (auto& [name, params] : threads.tasks) n.section(name, params);
}

}  // namespace pp::config
