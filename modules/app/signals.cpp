// The stop flag and its signal handlers.
#include "app/signals.hpp"

#include <signal.h>
#include <time.h>

#include <atomic>
#include <cstdint>

namespace pp::app {

namespace {
std::atomic<bool> g_stop{false};
std::atomic<int64_t> g_first_ns{0};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");
static_assert(std::atomic<int64_t>::is_always_lock_free, "set from a signal handler");

int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void on_signal(int sig) {
  const int64_t now = monotonic_ns();
  if (!g_stop.exchange(true)) {
    g_first_ns.store(now);
    return;
  }
  if (now - g_first_ns.load() > 1'000'000'000) {
    signal(sig, SIG_DFL);
    raise(sig);
  }
}
}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool stop_requested() noexcept { return g_stop.load(); }

}  // namespace pp::app
