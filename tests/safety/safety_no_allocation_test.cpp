// No heap allocation after construction: this executable replaces the global operator new/delete with
// counting versions (which is why it is its own test binary) and drives the monitor through normal
// driving, the 5 cm stop, the fallback turn and every fault, counting allocations in between.
#include <catch2/catch.hpp>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "safety_test_world.hpp"

using pp::test::g_allocations;
using pp::test::g_counting;

using namespace pp;
using namespace pp::safety;
using namespace pp::safety::test;

namespace {

// Counts the allocations made while f runs.
template <typename F>
long allocations_during(F&& f) {
  g_allocations = 0;
  g_counting = true;
  f();
  g_counting = false;
  return g_allocations;
}

}  // namespace

TEST_CASE("the allocation counter sees allocations", "[safety][alloc]") {
  const long n = allocations_during([] {
    std::vector<int> v(100);
    v[3] = 1;
  });
  CHECK(n == 1);
  // Also inside the safety library (construction allocates every buffer).
  CHECK(allocations_during([] { SafetyMonitor m(SafetyParams{}); }) > 0);
}

TEST_CASE("no allocation in on_* and step after construction", "[safety][alloc]") {
  World w;  // constructs the monitor: allocations allowed here
  w.walls = room(-3.0, -3.0, 1.6, 0.35);
  w.walls.push_back({{0.8, -0.1}, {0.8, 0.1}});  // a post on the way
  const long n = allocations_during([&w] {
    w.request = {0.5, 0.0, 0.0};
    w.run(4.0);  // accelerate, stop at the post (sweeps and fallbacks)
    w.request = {0.2, 0.1, 0.8};
    w.run(1.0);
    w.request = {0.0, 0.0, 1.2};
    w.run(1.0);  // turning next to the left wall
    w.request = {-0.5, 0.2, 0.0};
    w.run(0.5);
    // Every fault, and its recovery.
    w.send_scans = false;
    w.run(0.3);
    w.send_scans = true;
    w.nan_fraction = 1.0;
    w.run(0.3);
    w.nan_fraction = 0.0;
    w.freeze_scan = true;
    w.run(0.3);
    w.freeze_scan = false;
    w.send_odometry = false;
    w.run(0.3);
    w.send_odometry = true;
    w.odometry_offset = {0.5, 0.0, 0.5};
    w.run(0.3);
    w.send_requests = false;
    w.run(0.3);
    w.send_requests = true;
    w.request = {std::nan(""), 0.0, 0.0};
    w.run(0.2);
    w.request = {0.3, 0.0, 0.0};
    w.send_control_heartbeat = false;
    w.run(0.4);
    w.send_control_heartbeat = true;
    w.control_misses = 100;
    w.run(0.2);
    w.send_obstacles = false;
    w.run(1.5);
    w.monitor.clear_latched();
  });
  CHECK(n == 0);
  CHECK(w.status.header.seq > 1000);  // it really ran
}
