// Issue 7, stress: the hospital demo in real time while stress-ng keeps every CPU busy and a
// memory stressor churns 256 MB. The mission must still succeed without contact and with 5 cm of
// clearance, and the safety thread must miss no deadline; the health table and the latency
// histograms under load go to the test's output.
//
// A deadline miss is picopilot's only where the machine could have kept the deadline at all. On a
// virtual machine the host stops a vCPU now and then (on the Firecracker VM this was written on,
// cyclictest at SCHED_FIFO 90 woke up to 15 ms late without load and 107 ms late beside
// stress-ng's vm stressor), and no priority inside the guest helps. So probes, threads that only
// wake up, run beside the mission at the safety thread's priority, one pinned to each CPU, every
// millisecond: a CPU that stops for the safety thread's 5 ms deadline makes its probe at least
// 4 ms late. Where no probe was that late, the safety thread must have missed no deadline; where
// one was, the test says so and cannot judge the safety thread on this machine.
#include <sched.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "msgs/thread_health.hpp"
#include "msgs/topics.hpp"
#include "referee/report.hpp"
#include "rt/executor.hpp"
#include "rt/health.hpp"
#include "stress_support.hpp"
#include "system/system.hpp"

using namespace pp;

namespace {

struct Counts {
  uint64_t cycles = 0, misses = 0, skipped = 0;
  rt::SchedMode sched = rt::SchedMode::not_started;
};

Counts counts_of(const rt::Task& task) {
  const rt::TaskStats& s = task.stats();
  return {s.cycles.load(), s.deadline_misses.load(), s.skipped_cycles.load(), s.sched.load()};
}

}  // namespace

TEST_CASE("stress: hospital demo in real time with stress-ng loading every CPU and 256 MB of memory") {
  const std::string stress_ng = test::StressNg::find();
  if (stress_ng.empty()) {
    FAIL(
        "stress-ng is not installed; scripts/setup.sh installs it (apt-get install stress-ng). "
        "This test needs it to load the machine and does not pass without it.");
  }
  // The demo takes about 55 s; a run that has not ended in 240 s has failed anyway.
  test::Loaded run = test::load_shipped("hospital_demo.yaml", [](scenario::Scenario& s) { s.time_limit_s = 240.0; });
  rt::Bus& bus = test::bus();  // started before the load: the bus's start-up is not under test

  const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
  const std::vector<std::string> args{"--cpu", std::to_string(cpus), "--vm", "1", "--vm-bytes",
                                      "256M",  "--timeout",          "300s"};
  std::cout << "load: " << stress_ng;
  for (const std::string& a : args) std::cout << " " << a;
  std::cout << std::endl;
  test::StressNg load;
  const std::string started = load.start(stress_ng, args);
  INFO(started);
  REQUIRE(started.empty());
  std::this_thread::sleep_for(std::chrono::seconds(2));  // its workers are running by now
  REQUIRE(load.running());

  const rt::TaskSpec safety_spec = system::TaskSpecs{}.safety;
  const rt::Nanos probe_period = rt::from_millis(1);
  std::vector<std::unique_ptr<rt::FunctionTask>> probes;
  rt::RealtimeExecutor probe_executor;
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  REQUIRE(sched_getaffinity(0, sizeof allowed, &allowed) == 0);
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (!CPU_ISSET(cpu, &allowed)) continue;
    rt::TaskSpec spec{"probe cpu" + std::to_string(cpu), probe_period, safety_spec.deadline - probe_period,
                      safety_spec.priority, cpu};
    probes.push_back(std::make_unique<rt::FunctionTask>(spec, [](rt::Nanos) {}));
    probe_executor.add(*probes.back());
  }
  std::thread probe_thread;
  struct ProbeStop {  // on every way out, a failed REQUIRE included
    rt::RealtimeExecutor& executor;
    std::thread& thread;
    ~ProbeStop() {
      executor.request_stop();
      if (thread.joinable()) thread.join();
    }
  } probe_stop{probe_executor, probe_thread};

  system::RunOptions options;
  options.clocking = system::Clocking::realtime;
  options.quiet = true;  // the health table below has the probes' rows as well
  options.before_start = [&](rt::Bus&) { probe_thread = std::thread([&] { probe_executor.run(); }); };
  // The health topic, as the safety monitor sees it: say when a thread misses a deadline, so a
  // miss can be placed in the run (one thread's overrun, or every thread stalled at once).
  rt::Subscriber<msgs::ThreadHealth> health(bus, topics::kHealth, rt::QueueKind::queued, 64);
  std::map<std::string, uint64_t> misses_seen;
  options.on_watch = [&](double t) {
    health.drain([&](const msgs::ThreadHealth& h) {
      uint64_t& seen = misses_seen[h.name];
      if (h.deadline_misses > seen) {
        std::printf("[%7.2f s] %s: %llu deadline misses so far (wake-up max %.1f ms)\n", t, h.name,
                    static_cast<unsigned long long>(h.deadline_misses), rt::to_micros(h.wakeup_max_ns) / 1000.0);
        seen = h.deadline_misses;
      }
    });
  };
  bool loaded_throughout = false;
  Counts safety, reference;  // reference: the probes' sums
  options.on_stopped = [&](const std::vector<const rt::Task*>& tasks) {
    loaded_throughout = load.running();  // the clock just stopped: was the load on until now?
    probe_executor.request_stop();
    probe_thread.join();
    safety = counts_of(test::task_named(tasks, "safety"));
    std::vector<const rt::Task*> all = tasks;
    for (const auto& p : probes) {
      const Counts c = counts_of(*p);
      reference.cycles += c.cycles;
      reference.misses += c.misses;
      reference.sched = c.sched;
      all.push_back(p.get());
    }
    std::cout << "under load, with the probes (no work, the safety thread's priority, every 1 ms, "
                 "deadline 4 ms):\n";
    rt::print_health_table(std::cout, all, probe_executor.degraded());
    test::print_latency_histograms(std::cout, all);
    std::cout.flush();
  };
  auto report = system::run_scenario(bus, run.scenario, run.map, {}, options);
  load.stop();
  INFO(report.error());
  REQUIRE(report.ok());
  const referee::Report& r = *report;

  std::printf(
      "mission %s in %.1f s under load; collisions %d, min clearance %.3f m\n"
      "safety thread (%s): %llu cycles, %llu deadline misses, %llu skipped; "
      "probes (%s): %llu cycles, %llu deadline misses\n",
      r.success ? "succeeded" : "FAILED", r.sim_time_s, r.collisions, r.min_clearance_m, rt::to_string(safety.sched),
      static_cast<unsigned long long>(safety.cycles), static_cast<unsigned long long>(safety.misses),
      static_cast<unsigned long long>(safety.skipped), rt::to_string(reference.sched),
      static_cast<unsigned long long>(reference.cycles), static_cast<unsigned long long>(reference.misses));
  std::fflush(stdout);
  std::string failures;
  for (const std::string& f : r.failures) failures += "\n  " + f;
  INFO("referee:" << failures);
  CHECK(loaded_throughout);
  CHECK(r.success);
  CHECK(r.cabinets_visited == r.cabinets_requested);
  CHECK(r.collisions == 0);
  CHECK(r.min_clearance_m >= 0.05);
  CHECK(safety.cycles > 0);
  REQUIRE(reference.cycles > 0);
  if (reference.misses == 0) {
    INFO(
        "no CPU stopped for the safety thread's deadline (every probe kept its own), so these "
        "misses are picopilot's");
    CHECK(safety.misses == 0);
    CHECK(safety.skipped == 0);
  } else {
    WARN(
        "this machine cannot hold the safety thread's deadline: threads that only wake up, at "
        "its priority ("
        << safety_spec.priority << ", " << rt::to_string(reference.sched) << "), one per CPU, were more than 4 ms late "
        << reference.misses << " times in " << reference.cycles
        << " wake-ups (a virtual machine? no real-time scheduling?); the "
           "safety thread's "
        << safety.misses << " misses are not judged here");
  }
}
