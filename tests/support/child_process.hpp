// A child process for the service tests: started with posix_spawn, its output in a file, killed
// (SIGKILL) when the object goes, so that no test leaves a RouDi or a picopilot behind.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace pp::test {

class ChildProcess {
 public:
  // Starts argv[0] (a path) with its output (stdout and stderr) appended to `log_path`, in this
  // process's environment plus `env` ("NAME=value" entries).
  ChildProcess(const std::vector<std::string>& argv, const std::string& log_path,
               const std::vector<std::string>& env = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  void signal(int sig);
  // Waits up to timeout_s for the exit; its exit status, or nothing (still running, or killed by
  // a signal: then -signal).
  std::optional<int> wait(double timeout_s);
  const std::string& log_path() const { return log_path_; }
  // The last `lines` lines of the log, for a failure message.
  std::string log_tail(int lines = 30) const;

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::string log_path_;
};

}  // namespace pp::test
