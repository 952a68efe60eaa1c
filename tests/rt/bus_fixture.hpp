// One embedded bus per test process (iceoryx allows one RouDi per machine; ctest runs each test
// case as its own process, holding the "roudi" resource lock).
#pragma once

#include <catch2/catch.hpp>

#include "rt/bus.hpp"

inline pp::rt::Bus& test_bus() {
  static std::unique_ptr<pp::rt::Bus> bus = [] {
    auto started = pp::rt::Bus::start(pp::rt::BusMode::embedded, "picopilot_rt_test");
    if (!started) FAIL("cannot start the embedded bus: " << started.error());
    return std::move(started.value());
  }();
  return *bus;
}
