// What the stress tests share (besides ../support/shipped_scenario.hpp): the process's resident memory,
// a stress-ng child that cannot outlive the test, and the latency histograms of a run's tasks.
#pragma once

#include <sys/types.h>

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "../support/shipped_scenario.hpp"
#include "map/map.hpp"
#include "rt/bus.hpp"
#include "rt/task.hpp"
#include "scenario/scenario.hpp"

namespace pp::test {

// VmRSS of this process in kB (from /proc/self/status), after returning the allocator's free
// heap to the system (malloc_trim).
long rss_kb();

// The run's task called `name` (REQUIREs that there is one).
const rt::Task& task_named(const std::vector<const rt::Task*>& tasks, const std::string& name);

// stress-ng as a child process in its own process group. The destructor ends the whole group (on
// every way out of a test, a failed REQUIRE included); if the test process dies without it, the
// kernel kills the child (PR_SET_PDEATHSIG) and stress-ng's own --timeout ends its workers.
class StressNg {
 public:
  // The full path of stress-ng on PATH, or empty.
  static std::string find();
  // Starts `path` with `args`; empty on success, else why not.
  std::string start(const std::string& path, const std::vector<std::string>& args);
  // Still running (not exited, not killed).
  bool running();
  // Ends the group now (idempotent).
  void stop() noexcept;
  ~StressNg() { stop(); }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

// Wake-up latency and execution time of every task as histograms (cycles per power-of-two bin
// of nanoseconds), the table the health output shows under load.
void print_latency_histograms(std::ostream& out, const std::vector<const rt::Task*>& tasks);

}  // namespace pp::test
