// "picopilot demo" (the default for now): starts the bus and the demo tasks, prints a health line
// per period and the health table at exit.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "app/app_config.hpp"
#include "app/cli.hpp"
#include "app/demo_tasks.hpp"
#include "app/signals.hpp"
#include "rt/bus.hpp"
#include "rt/executor.hpp"
#include "rt/health.hpp"
#include "rt/log.hpp"

namespace pp::app {

namespace {

// Long on purpose: the demo in the order it runs (configuration, bus, its tasks, the run in lockstep
// or real time, the health table), each start-up failure leaving early with its own message.
// NOLINTNEXTLINE(readability-function-size)
int run_demo(const Args& args) {
  const std::string path = args.value_or("--config", default_config_path());
  auto config = load_app_config(path);
  if (!config) {
    std::fprintf(stderr, "picopilot: %s\n", config.error().c_str());
    return kExitUsage;
  }
  auto duration = args.number("--duration", 3.0, 0.0, 1e7);
  if (!duration) {
    std::fprintf(stderr, "picopilot demo: %s (see picopilot demo --help)\n", duration.error().c_str());
    return kExitUsage;
  }
  const bool lockstep = args.flag("--lockstep");
  // In lockstep the demo talks to no other process: the in-process bus (see run_common.cpp).
  const auto mode = lockstep && !args.value("--bus") ? rt::BusMode::in_process
                                                     : rt::parse_bus_mode(args.value_or("--bus", config->bus.mode));

  install_stop_handlers();
  rt::Logger::global().start();
  auto bus = rt::Bus::start(*mode, "picopilot");
  if (!bus) {
    std::fprintf(stderr, "picopilot: %s\n", bus.error().c_str());
    rt::Logger::global().stop();
    return kExitFailure;
  }

  const rt::TaskSpec scan_spec = task_spec(*config, "demo_scan");
  DemoScanSource scans(**bus, scan_spec);
  DemoOdometrySource odometry(**bus, task_spec(*config, "demo_fast"));
  DemoConsumer consumer(**bus, task_spec(*config, "demo_consume"), scan_spec.period);
  const std::vector<const rt::Task*> watched = {&scans, &odometry, &consumer};
  rt::HealthPublisher health(**bus, task_spec(*config, "health"), watched);
  const std::vector<rt::Task*> tasks = {&scans, &odometry, &consumer, &health};
  const std::vector<const rt::Task*> all(tasks.begin(), tasks.end());

  char how_long[64] = "until Ctrl-C";
  if (*duration > 0) std::snprintf(how_long, sizeof how_long, "for %g s", *duration);
  std::printf("picopilot demo: bus %s, %s clock, %s, config %s\n", rt::to_string(*mode),
              lockstep ? "simulated (lockstep)" : "monotonic", how_long, path.c_str());
  std::fflush(stdout);

  const double print_period = config->health.print_period_s;
  double next_print = print_period;
  auto report = [&](double t, bool degraded_now) {
    if (print_period > 0 && t >= next_print) {
      next_print += print_period;
      std::printf("%s\n", rt::health_line(watched, rt::from_seconds(t), degraded_now).c_str());
      std::fflush(stdout);
    }
  };
  const double limit = *duration > 0 ? *duration : 1e300;

  bool degraded = false;
  if (lockstep) {
    rt::SimClock clock;
    rt::LockstepExecutor executor(clock);
    for (rt::Task* t : tasks) executor.add(*t);
    const rt::Nanos end = rt::from_seconds(std::min(limit, 1e9));
    rt::Nanos t = 0;
    while (t < end && !stop_requested()) {
      t = std::min(end, t + rt::from_millis(100));
      executor.run_until(t);
      report(rt::to_seconds(t), false);
    }
  } else {
    rt::RtPolicy policy;
    policy.realtime = !args.flag("--no-realtime");
    rt::RealtimeExecutor executor(policy);
    for (rt::Task* t : tasks) executor.add(*t);
    std::thread runner([&] { executor.run(); });
    const auto start = std::chrono::steady_clock::now();
    while (!stop_requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (t >= limit) break;
      report(t, executor.degraded());
    }
    executor.request_stop();
    runner.join();
    degraded = executor.degraded();
  }
  rt::Logger::global().stop();

  std::printf("\n");
  rt::print_health_table(std::cout, all, degraded);
  std::printf(
      "bus: scans %llu published, %llu received, %llu missed; odometry %llu published, %llu "
      "received, %llu missed; stale-scan cycles %llu\n",
      static_cast<unsigned long long>(scans.published()), static_cast<unsigned long long>(consumer.scans().received()),
      static_cast<unsigned long long>(consumer.scans().missed()), static_cast<unsigned long long>(odometry.published()),
      static_cast<unsigned long long>(consumer.odometry().received()),
      static_cast<unsigned long long>(consumer.odometry().missed()),
      static_cast<unsigned long long>(consumer.stale_cycles()));
  if (stop_requested()) std::printf("stopped by signal\n");
  return kExitOk;
}

const bool registered = register_command({
    "demo",
    "start the bus and a few demo threads exchanging messages; print health",
    "Starts the iceoryx bus (embedded RouDi by default) and four tasks: a 30 Hz laser scan source\n"
    "(demo_scan), a 100 Hz odometry source (demo_fast), a consumer woken by every sample and at\n"
    "least once per period (demo_consume), and the 1 Hz health publisher (health). Periods,\n"
    "deadlines, priorities and CPUs come from the configuration's threads section. Prints a\n"
    "health line every health.print_period_s and the health table at exit. Threads run with\n"
    "SCHED_FIFO where permitted; otherwise picopilot warns once and runs degraded (SCHED_OTHER).\n"
    "Ctrl-C stops cleanly.",
    {
        {"--duration", "S", "run S seconds (default 3; 0: until Ctrl-C)", {}},
        {"--lockstep", "", "run on a simulated clock, as fast as the CPU allows (deterministic)", {}},
        {"--no-realtime", "", "do not ask for SCHED_FIFO or mlockall (no degradation warning)", {}},
    },
    "",
    run_demo,
    1,
});

}  // namespace

}  // namespace pp::app
