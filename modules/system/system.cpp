// run_scenario: one run from start-up to the referee's verdict. Everything that allocates (maps,
// filters, costmaps, iceoryx ports) is built first (graph.cpp); the tasks' steps then run without
// allocation, in lockstep or in real time, while the main thread watches the run (run_watch.cpp).
#include "system/system.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "rt/executor.hpp"
#include "rt/service_notify.hpp"
#include "rt/version.hpp"
#include "system/graph.hpp"
#include "system/run_watch.hpp"

namespace pp::system {
namespace {

std::atomic<bool> g_interrupted{false};

// A task counts as alive for systemd's watchdog while it started a cycle within two periods plus
// this (the safety monitor's heartbeat_max_age is of the same size).
constexpr rt::Nanos kLivenessGrace = rt::from_millis(250);

// Simulated time in steps of 100 ms, each followed by a look at the run.
void run_lockstep(Graph& g, RunWatch& watch, const RunOptions& options) {
  rt::SimClock clock;
  rt::LockstepExecutor executor(clock);
  for (rt::Task* t : g.tasks) executor.add(*t);
  const rt::Nanos chunk = rt::from_millis(100);
  rt::Nanos t = 0;
  do {
    t += chunk;
    executor.run_until(t);
  } while (!watch(rt::to_seconds(t)));
  if (!options.quiet) rt::print_health_table(std::cout, g.watched, false);
}

// The real-time executor on its threads; the main thread tells systemd (ready, watchdog while
// every task is alive, stopping) and looks at the run every 50 ms.
void run_realtime(Graph& g, RunWatch& watch, const scenario::Scenario& scenario, const RunOptions& options) {
  rt::RealtimeExecutor executor;
  for (rt::Task* t : g.tasks) executor.add(*t);
  const rt::TaskLiveness liveness(g.watched, kLivenessGrace);
  std::thread runner([&] { executor.run(); });
  const auto start = std::chrono::steady_clock::now();
  bool ready = false;
  while (true) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!ready && liveness.all_started()) {
      ready = true;
      rt::notify_ready();
      // systemctl status names the build that runs (the later lines are the mission's decisions).
      rt::notify_status(rt::version_line() + ": running " + title_of(scenario));
    }
    if (ready) rt::notify_watchdog_if_alive(liveness, rt::monotonic_now());
    if (watch(t)) break;
  }
  rt::notify_stopping();
  executor.request_stop();
  runner.join();
  if (!options.quiet) rt::print_health_table(std::cout, g.watched, executor.degraded());
}

// The escape's confirmed openings on the run picture, from its odometry frame (which starts at
// the start pose) to the map.
void mark_openings(nodes::SimNode& sim, const nodes::EscapeNode& escape) {
  const Pose2 origin = sim.world().start_pose();
  const mission::OpeningMemory& openings = escape.mission().openings();
  for (int i = 0; i < openings.count(); ++i) {
    const mission::Opening& o = openings[i];
    if (o.sightings < openings.params().confirm_detections) continue;
    record::OpeningMark mark;
    mark.entrance = {transform(origin, o.a), transform(origin, o.b)};
    mark.index = i;
    mark.kind = o.state == mission::OpeningState::dead_end ? record::OpeningMark::Kind::dead_end
                : o.state == mission::OpeningState::exit   ? record::OpeningMark::Kind::exit
                                                           : record::OpeningMark::Kind::candidate;
    sim.add_opening(mark);
  }
}

}  // namespace

safety::SafetyParams pico_safety_params() {
  safety::SafetyParams p;
  p.max_speed = 0.497;
  p.max_turn = 1.193;
  p.min_clearance = 0.06;  // 5 cm plus the laser's noise
  return p;
}

nodes::ControlNodeConfig pico_control_config() {
  nodes::ControlNodeConfig c;
  c.local.stop_clearance = 0.08;
  return c;
}

mission::HospitalConfig pico_hospital_config() {
  mission::HospitalConfig c;
  c.localize_turn_rate = 0.8;
  return c;
}

sensing::ScanParams pico_scan_params() {
  sensing::ScanParams p;
  p.min_valid_fraction = 0.02;
  return p;
}

void interrupt() noexcept { g_interrupted.store(true); }

Result<referee::Report> run_scenario(rt::Bus& bus, const scenario::Scenario& scenario, const map::Map& map,
                                     const Parameters& parameters, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  g_interrupted.store(false);
  if (options.part != Part::all && options.clocking != Clocking::realtime)
    return Error{"the base and controller processes run on the real clock only"};
  if (options.part != Part::controller && options.base == BaseKind::ros && options.clocking != Clocking::realtime)
    return Error{"--base ros runs on the real clock: lockstep has no meaning against a real robot"};

  auto graph = build_graph(bus, scenario, map, parameters, options);
  if (!graph) return Error{graph.error()};
  Graph& g = **graph;
  RunWatch watch(bus, g, scenario, options, g_interrupted);

  if (options.before_start) options.before_start(bus);
  if (options.clocking == Clocking::lockstep)
    run_lockstep(g, watch, options);
  else
    run_realtime(g, watch, scenario, options);
  if (g.ros && !options.quiet) std::printf("%s\n", g.ros->summary().c_str());
  if (options.on_stopped) options.on_stopped(g.watched);
  if (options.after_stop) options.after_stop(bus);

  if (!g.sim) {
    referee::Report report;
    report.mission = scenario::mission_name(scenario.mission);
    report.success = watch.succeeded();
    return report;
  }
  g.sim->set_wall_time_s(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
  referee::Report report = g.sim->report();
  if (!options.record_dir.empty()) {
    if (g.escape) mark_openings(*g.sim, *g.escape);
    const std::string verdict = report.success ? "success" : "FAILED";
    auto png = g.sim->write_png(options.record_dir + "/run.png", verdict);
    if (!png)
      std::fprintf(stderr, "picopilot: %s\n", png.error().c_str());
    else if (!options.quiet)
      std::printf("picture: %s\n", png.value().c_str());
  }
  return report;
}

}  // namespace pp::system
