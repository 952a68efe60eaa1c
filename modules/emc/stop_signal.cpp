// The stop flag of an emc program and its signal handlers.
#include "emc/stop_signal.hpp"

#include <signal.h>

#include <atomic>

namespace pp::emc {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

void on_signal(int sig) {
  g_stop.store(true);
  signal(sig, SIG_DFL);  // async-signal-safe; the next one acts as usual
}

void install(int sig) noexcept {
  struct sigaction old {};
  if (sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) return;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // iceoryx's calls carry on; clock_nanosleep still returns early
  sigaction(sig, &sa, nullptr);
}

}  // namespace

void install_stop_handlers() noexcept {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  install(SIGINT);
  install(SIGTERM);
}

bool stop_requested() noexcept { return g_stop.load(); }

}  // namespace pp::emc
