// Ctrl-C in an emc program: the first one sets the stop flag and the second acts as usual; a
// handler the program set itself is left alone. In forked children, away from Catch's handlers.
#include "emc/stop_signal.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <functional>

namespace {

// Runs f in a child with default signal dispositions; returns its wait status.
int in_child(const std::function<int()>& f) {
  const pid_t pid = fork();
  if (pid == 0) {
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    _exit(f());
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

volatile sig_atomic_t g_own_handler_calls = 0;
void own_handler(int) { g_own_handler_calls = g_own_handler_calls + 1; }

}  // namespace

TEST_CASE("emc stop: first SIGINT sets the flag, the second kills", "[emc]") {
  const int status = in_child([] {
    pp::emc::install_stop_handlers();
    if (pp::emc::stop_requested()) return 2;
    raise(SIGINT);
    if (!pp::emc::stop_requested()) return 3;
    raise(SIGINT);
    return 4;  // not reached: the default action ends the process
  });
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
}

TEST_CASE("emc stop: SIGTERM stops as well", "[emc]") {
  const int status = in_child([] {
    pp::emc::install_stop_handlers();
    raise(SIGTERM);
    return pp::emc::stop_requested() ? 0 : 3;
  });
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}

TEST_CASE("emc stop: the program's own SIGINT handler is kept", "[emc]") {
  const int status = in_child([] {
    signal(SIGINT, own_handler);
    pp::emc::install_stop_handlers();
    raise(SIGINT);
    raise(SIGINT);
    return g_own_handler_calls == 2 && !pp::emc::stop_requested() ? 0 : 3;
  });
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}
