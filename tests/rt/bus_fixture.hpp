// One bus per test process: embedded (iceoryx allows one RouDi per machine; ctest runs each test
// case as its own process, holding the "roudi" resource lock), or in-process where the binary is
// built with PICOPILOT_TEST_IN_PROCESS (the same behavioural tests on the other backend, no lock).
#pragma once

#include <catch2/catch.hpp>

#include "rt/bus.hpp"

#ifdef PICOPILOT_TEST_IN_PROCESS
constexpr pp::rt::BusMode kTestBusMode = pp::rt::BusMode::in_process;
#else
constexpr pp::rt::BusMode kTestBusMode = pp::rt::BusMode::embedded;
#endif

inline pp::rt::Bus& test_bus() {
  static std::unique_ptr<pp::rt::Bus> bus = [] {
    auto started = pp::rt::Bus::start(kTestBusMode, "picopilot_rt_test");
    if (!started) FAIL("cannot start the test bus: " << started.error());
    return std::move(started.value());
  }();
  return *bus;
}
