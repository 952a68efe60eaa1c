// The runners that need no RouDi, run briefly: the right number of samples, the series and notes
// they promise, the scheduling they report. No timing is asserted.
#include <catch2/catch.hpp>

#include "bench/bus_latency.hpp"
#include "bench/loop_latency.hpp"
#include "bench/module_cycles.hpp"

using namespace pp::bench;

TEST_CASE("the Unix domain socket and the message queue carry exactly the samples asked for") {
  BusOptions o;
  o.samples = 40;
  o.rate_hz = 2000;
  o.realtime = false;
  const TransportRun uds = run_uds(o, nullptr);
  CHECK(uds.error.empty());
  CHECK(uds.latency.key == "uds");
  CHECK(uds.latency.summary.n == 40);
  CHECK(uds.latency.samples.size() == 40);
  CHECK(uds.lost == 0);
  CHECK(uds.latency.summary.min > 0.0);
  CHECK_FALSE(uds.sender_fifo);
  const TransportRun mq = run_mqueue(o, nullptr);
  if (mq.error.empty()) {
    CHECK(mq.latency.summary.n == 40);
    CHECK(mq.lost == 0);
  } else {
    CHECK(mq.error.rfind("mqueue: mq_open", 0) == 0);  // e.g. msgsize_max too small, said so
    CHECK(mq.latency.summary.n == 0);
  }
}

TEST_CASE("the loop benchmark without real time or cyclictest reports only our thread, and says so") {
  LoopOptions o;
  o.cycles = 50;
  o.realtime = false;
  o.cyclictest = false;
  const Section s = run_loop(o, nullptr);
  REQUIRE(s.series.size() == 1);
  CHECK(s.series[0].key == "rt_executor");
  CHECK(s.series[0].summary.n == 50);
  CHECK(s.info["rt_executor_sched"] == "other");
  CHECK(s.ratios.empty());
  CHECK(std::find(s.notes.begin(), s.notes.end(), "cyclictest not run (--no-cyclictest)") != s.notes.end());
  CHECK(std::find(s.notes.begin(), s.notes.end(), "our thread ran on SCHED_OTHER (real time not asked)") !=
        s.notes.end());
}

TEST_CASE("a missing cyclictest leaves our thread's figures and a note naming the path") {
  LoopOptions o;
  o.cycles = 20;
  o.realtime = false;
  o.cyclictest_path = "/nonexistent/cyclictest";
  const Section s = run_loop(o, nullptr);
  REQUIRE(s.series.size() == 1);
  CHECK(s.series[0].summary.n == 20);
  CHECK(std::find(s.notes.begin(), s.notes.end(),
                  "cyclictest: /nonexistent/cyclictest not found (install rt-tests); only our thread is reported") !=
        s.notes.end());
}

TEST_CASE("the safety cycle measures step and reaction and remember() in each of its four scenes") {
  ModuleOptions o;
  o.samples = 10;  // 100 cycles per scene
  const Section s = run_safety_cycle(o);
  REQUIRE(s.series.size() == 12);
  const char* keys[] = {"open_room_step",     "open_room_reaction",     "open_room_remember",
                        "corridor_step",      "corridor_reaction",      "corridor_remember",
                        "wall_ahead_step",    "wall_ahead_reaction",    "wall_ahead_remember",
                        "blocked_curve_step", "blocked_curve_reaction", "blocked_curve_remember"};
  for (std::size_t i = 0; i < 12; ++i) {
    CHECK(s.series[i].key == keys[i]);
    CHECK(s.series[i].summary.n == 100);
  }
  // The reaction includes the step: never faster at the median.
  CHECK(s.series[1].summary.p50 >= s.series[0].summary.p50);
  CHECK(s.info["iterations"] == 100);
}
