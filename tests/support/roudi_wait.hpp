// For tests that start their own iox-roudi as a child process: wait until it holds the machine's
// RouDi lock, i.e. until other processes can connect to it.
#pragma once

#include <chrono>
#include <thread>

#include "rt/bus.hpp"

namespace pp::test {

inline bool wait_for_roudi(double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!rt::lock_holder(rt::roudi_lock_path())) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace pp::test
