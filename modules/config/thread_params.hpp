// Section "threads": period, deadline, priority and CPU of every task, by task name. The program
// lists the names it runs; a name in the file that no task has is an unknown key (a typo).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "config/config.hpp"

namespace pp::config {

struct ThreadParams {
  double period_ms = 10.0;
  double deadline_ms = 10.0;  // <= period_ms
  int priority = 50;          // SCHED_FIFO 1..99
  int cpu = -1;               // -1: any; else 0..(CPUs - 1) of this machine
  int stack_kb = 256;         // optional key, 64..65536
};

void read_section(Node& n, ThreadParams& params);

struct ThreadsConfig {
  ThreadsConfig() = default;
  explicit ThreadsConfig(const std::vector<std::string>& names);
  // One entry per task the program knows, in its order; every one is a required key.
  std::vector<std::pair<std::string, ThreadParams>> tasks;
  // nullptr if `name` is not one of the tasks.
  const ThreadParams* find(const std::string& name) const;
};

void read_section(Node& n, ThreadsConfig& threads);

// The highest CPU index the "cpu" key accepts on this machine.
int max_cpu_index();

}  // namespace pp::config
