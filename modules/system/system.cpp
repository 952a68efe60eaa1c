// run_scenario: one run from start-up to the referee's verdict. Everything that allocates (maps,
// filters, costmaps, iceoryx ports) is built here before the executor starts; the tasks' steps
// then run without allocation. The main thread watches the run: mission events, progress lines,
// stop conditions.
#include "system/system.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include "msgs/topics.hpp"
#include "nodes/control_node.hpp"
#include "nodes/escape_node.hpp"
#include "nodes/hospital_node.hpp"
#include "nodes/localization_node.hpp"
#include "nodes/obstacle_node.hpp"
#include "nodes/planning_node.hpp"
#include "nodes/safety_node.hpp"
#include "nodes/sensing_node.hpp"
#include "nodes/sim_node.hpp"
#include "referee/report_json.hpp"
#include "ros_link/ros_base.hpp"
#include "ros_link/ros_session.hpp"
#include "ros_link/ros_watch.hpp"
#include "rt/executor.hpp"
#include "rt/health.hpp"
#include "rt/service_notify.hpp"
#include "rt/version.hpp"

namespace pp::system {
namespace {

std::atomic<bool> g_interrupted{false};

// Command-request watchdog for an outside program: course programs often loop at 10 Hz.
constexpr double kExternalCommandMaxAge = 0.3;
// How long a run with base ros waits for the ROS master before it gives up.
constexpr double kMasterWaitS = 10.0;
// A task counts as alive for systemd's watchdog while it started a cycle within two periods plus
// this (the safety monitor's heartbeat_max_age is of the same size).
constexpr rt::Nanos kLivenessGrace = rt::from_millis(250);

// The controller-side graph, built for the scenario's mission.
struct Graph {
  std::unique_ptr<nodes::SimNode> sim;
  std::unique_ptr<ros_link::RosBase> ros;
  std::unique_ptr<ros_link::RosWatch> ros_watch;
  std::unique_ptr<nodes::SafetyNode> safety;
  std::unique_ptr<nodes::TeleopNode> teleop;
  std::unique_ptr<nodes::EscapeNode> escape;
  std::unique_ptr<nodes::PlanningNode> planning;
  std::unique_ptr<nodes::ControlNode> control;
  std::unique_ptr<nodes::HospitalNode> hospital;
  std::unique_ptr<nodes::SensingNode> sensing;
  std::unique_ptr<nodes::LocalizationNode> localization;
  std::unique_ptr<nodes::ObstacleNode> obstacles;
  std::unique_ptr<rt::HealthPublisher> health;
  std::vector<rt::Task*> tasks;
};

uint64_t refusals(const msgs::SafetyStatus& s) noexcept {
  return uint64_t{s.refused_commands} + s.refused_scans + s.refused_odometry + s.refused_requests;
}

// What the base and the safety monitor refused from a publisher they do not obey.
std::string refusal_line(const msgs::SafetyStatus& s) {
  char line[256];
  std::snprintf(line, sizeof line,
                "SAFETY FAULT foreign_publisher: refused base/cmd %u, base/scan %u, base/odom %u, "
                "request %u (from publishers the base and the safety monitor do not obey)",
                s.refused_commands, s.refused_scans, s.refused_odometry, s.refused_requests);
  return line;
}

std::string title_of(const scenario::Scenario& s) {
  std::string t = scenario::mission_name(s.mission);
  if (!s.cabinets.empty()) {
    t += "  cabinets";
    for (int c : s.cabinets) t += " " + std::to_string(c);
  }
  t += "  seed " + std::to_string(s.seed) + "  " + std::filesystem::path(s.source).filename().string();
  return t;
}

// An axis-aligned square of half-side h around p, as a start-area polygon.
map::Polygon square_around(const Pose2& p, double h) {
  const Vec2 a{p.x - h, p.y - h}, b{p.x + h, p.y - h}, c{p.x + h, p.y + h}, d{p.x - h, p.y + h};
  return map::Polygon{{{a, b}, {b, c}, {c, d}, {d, a}}};
}

// Says `text` with espeak-ng if it is installed, without waiting for it (never required).
void speak(const char* text) {
  static const bool available = ::access("/usr/bin/espeak-ng", X_OK) == 0;
  if (!available) return;
  char* const argv[] = {const_cast<char*>("espeak-ng"), const_cast<char*>(text), nullptr};
  pid_t pid = 0;
  if (::posix_spawn(&pid, "/usr/bin/espeak-ng", nullptr, nullptr, argv, environ) == 0) {
    std::thread([pid] { ::waitpid(pid, nullptr, 0); }).detach();
  }
}

// The simulated base with the scenario's world, and its recorder when the run is recorded.
Result<std::unique_ptr<nodes::SimNode>> make_sim(rt::Bus& bus, const map::Map& map,
                                                 const scenario::Scenario& scenario,
                                                 const Parameters& parameters, const RunOptions& options) {
  auto world = sim::World::create(map, scenario, parameters.sim);
  if (!world) return Error{scenario.source + ": " + world.error()};
  nodes::SimNodeOptions sim_options;
  sim_options.base = parameters.tasks.sim_base;
  sim_options.sensors = parameters.tasks.sim_sensors;
  if (!options.record_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.record_dir, ec);
    if (ec) return Error{"--record " + options.record_dir + ": " + ec.message()};
    record::Options r;
    r.title = title_of(scenario);
    r.finish_line = scenario.finish_line;
    r.cabinets = scenario.cabinets;
    r.view = options.view;
    if (options.video) r.video_path = options.record_dir + "/run.avi";
    sim_options.record = r;
  }
  return std::make_unique<nodes::SimNode>(bus, map, scenario, std::move(*world), sim_options);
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

Result<referee::Report> run_scenario(rt::Bus& bus, const scenario::Scenario& scenario,
                                     const map::Map& map,
                                     const Parameters& parameters, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  g_interrupted.store(false);
  const bool base = options.part != Part::controller;        // simulator, safety, referee
  const bool controller = options.part != Part::base;        // everything that decides
  if (options.part != Part::all && options.clocking != Clocking::realtime)
    return Error{"the base and controller processes run on the real clock only"};
  const bool ros_base = base && options.base == BaseKind::ros;
  if (ros_base && options.clocking != Clocking::realtime)
    return Error{"--base ros runs on the real clock: lockstep has no meaning against a real robot"};

  const TaskSpecs& specs = parameters.tasks;
  map::Map localization_map = map;  // declared before the nodes: outlives them
  Graph g;
  safety::SafetyParams safety_params = parameters.safety;
  if (ros_base) {
    auto ros = ros_link::start_ros("picopilot", kMasterWaitS);
    if (!ros) return Error{ros.error()};
    g.ros = std::make_unique<ros_link::RosBase>(bus, options.robot, specs.ros_link);
    g.ros_watch = std::make_unique<ros_link::RosWatch>(
        bus, options.robot, scenario.mission == scenario::Mission::hospital ? &map : nullptr);
    safety_params.max_speed = std::min(safety_params.max_speed, options.robot.max_speed);
    safety_params.max_turn = std::min(safety_params.max_turn, options.robot.max_turn_rate);
  } else if (base) {
    auto sim = make_sim(bus, map, scenario, parameters, options);
    if (!sim) return Error{sim.error()};
    g.sim = std::move(*sim);
  }

  if (controller) {
    g.sensing = std::make_unique<nodes::SensingNode>(bus, specs.sensing, parameters.scan,
                                                     parameters.odometry);
  }
  if (!options.teleop && !options.external_controller &&
      scenario.mission == scenario::Mission::escape) {
    // The escape room is solved from the laser alone: no map, no localization, no obstacle
    // tracking (so the safety monitor holds the robot to the 0.3 m/s of "someone may be near").
    safety_params.watched_threads = {specs.escape.name, specs.sensing.name};
    mission::EscapeConfig escape = parameters.escape;
    if (options.escape_strategy) escape.strategy = *options.escape_strategy;
    if (controller) g.escape = std::make_unique<nodes::EscapeNode>(bus, specs.escape, escape);
  } else {
    // The safety monitor needs fresh Obstacles to allow more than 0.3 m/s. Teleop knows where the
    // robot starts (as an operator would tell it), so localization starts from a small area
    // around that pose instead of the map's start area.
    if (options.teleop || options.external_controller) {
      safety_params.watched_threads = {specs.localization.name};
      if (options.teleop) {
        safety_params.watched_threads.push_back(specs.teleop.name);
        if (controller) g.teleop = std::make_unique<nodes::TeleopNode>(
            bus, specs.teleop, nodes::with_controller_faults(*options.teleop, scenario.faults));
      }
      if (!scenario.random_start) localization_map.start_area = square_around(scenario.start, 0.15);
    }
    if (controller) {
      g.localization = std::make_unique<nodes::LocalizationNode>(
          bus, specs.localization, localization_map, parameters.localization);
      g.obstacles = std::make_unique<nodes::ObstacleNode>(bus, specs.obstacles, map,
                                                          parameters.scan, parameters.tracker);
    }
    if (!options.teleop && !options.external_controller &&
        scenario.mission == scenario::Mission::hospital) {
      auto mission = mission::HospitalMission::create(map, scenario.cabinets, parameters.hospital);
      if (!mission) return Error{scenario.source + ": " + mission.error()};
      safety_params.watched_threads = {specs.localization.name, specs.control.name, specs.mission.name};
      if (controller) {
        g.planning = std::make_unique<nodes::PlanningNode>(bus, specs.planning, map, parameters.planning);
        g.control = std::make_unique<nodes::ControlNode>(bus, specs.control, map, parameters.control);
        g.hospital = std::make_unique<nodes::HospitalNode>(bus, specs.mission, std::move(*mission),
                                                           parameters.scan);
      }
    }
  }
  // An outside program (an emc program) sends its base references at its own rate, often 10 Hz.
  if (options.external_controller)
    safety_params.command_max_age = std::max(safety_params.command_max_age, kExternalCommandMaxAge);
  if (base) g.safety = std::make_unique<nodes::SafetyNode>(bus, specs.safety, safety_params);
  if (g.sim) nodes::bind_base(*g.sim, *g.safety);
  if (g.ros) nodes::bind_base(*g.ros, *g.safety);

  if (g.sim) g.tasks = {&g.sim->base_task(), &g.sim->sensor_task(), g.safety.get()};
  if (g.ros) g.tasks = {&g.ros->link_task(), g.safety.get()};
  for (rt::Task* t : std::initializer_list<rt::Task*>{
           g.teleop.get(), g.escape.get(), g.sensing.get(), g.localization.get(), g.obstacles.get(),
           g.planning.get(), g.control.get(), g.hospital.get()}) {
    if (t != nullptr) g.tasks.push_back(t);
  }
  std::vector<const rt::Task*> watched(g.tasks.begin(), g.tasks.end());
  g.health = std::make_unique<rt::HealthPublisher>(bus, specs.health, watched);
  g.tasks.push_back(g.health.get());
  watched.push_back(g.health.get());

  rt::Subscriber<msgs::MissionEvent> events(bus, topics::kMissionEvent, rt::QueueKind::queued, 64);
  rt::Subscriber<msgs::SafetyStatus> safety_status(bus, topics::kSafetyStatus);

  const double limit_s =
      options.teleop ? std::min(scenario.time_limit_s, options.teleop->total_s() + options.settle_s)
                     : scenario.time_limit_s;
  bool mission_over = false;
  bool mission_succeeded = false;
  ros_link::LinkState link = ros_link::LinkState::waiting;
  double next_progress = options.progress_period_s;
  uint64_t refusals_told = 0;
  double refusals_told_t = -1e9;
  // One look at the run from the main thread: events, progress, stop conditions.
  auto watch = [&](double t) {
    if (options.on_watch) options.on_watch(t);
    events.drain([&](const msgs::MissionEvent& e) {
      if (e.kind == msgs::MissionEventKind::announcement) {
        // The simulator prints the speech; in real time it is also spoken where espeak-ng exists.
        if (options.clocking == Clocking::realtime) speak(e.text);
        return;
      }
      std::printf("[%7.2f s] %s\n", t, e.text);
      rt::notify_status(e.text);  // systemctl status shows the mission's last decision
      if (e.kind == msgs::MissionEventKind::success || e.kind == msgs::MissionEventKind::failure ||
          e.kind == msgs::MissionEventKind::ended) {
        mission_over = true;
        mission_succeeded = e.kind == msgs::MissionEventKind::success;
      }
    });
    safety_status.update();
    // A stray publisher is told at once, then at most once a second while it keeps at it.
    if (const msgs::SafetyStatus* s = safety_status.latest();
        s != nullptr && refusals(*s) != refusals_told && t - refusals_told_t >= 1.0) {
      refusals_told = refusals(*s);
      refusals_told_t = t;
      const std::string line = refusal_line(*s);
      std::printf("[%7.2f s] %s\n", t, line.c_str());
      rt::notify_status(line);
    }
    if (g.ros && g.ros->state() != link) {
      link = g.ros->state();
      const std::string line = std::string("robot link: ") + ros_link::to_string(link);
      std::printf("[%7.2f s] %s\n", t, line.c_str());
      rt::notify_status(line);  // systemctl status shows that the robot went away, or came back
    }
    if (!options.quiet && t >= next_progress) {
      next_progress += options.progress_period_s;
      const msgs::SafetyStatus* s = safety_status.latest();
      if (g.sim) {
        const Pose2 p = g.sim->world().pose();
        std::printf("[%7.2f s] robot (%.2f, %.2f, %+.2f)  safety %s  clearance %.2f m\n", t, p.x,
                    p.y, p.theta, s ? msgs::to_string(s->state) : "-", s ? s->min_clearance : 0.0);
      } else if (g.ros) {
        std::printf("[%7.2f s] robot link %s  safety %s  clearance %.2f m\n", t,
                    ros_link::to_string(link), s ? msgs::to_string(s->state) : "-",
                    s ? s->min_clearance : 0.0);
      } else {
        std::printf("[%7.2f s] safety %s  clearance %.2f m\n", t,
                    s ? msgs::to_string(s->state) : "-", s ? s->min_clearance : 0.0);
      }
    }
    std::fflush(stdout);
    return mission_over || t >= limit_s || g_interrupted.load();
  };

  if (options.before_start) options.before_start(bus);

  if (options.clocking == Clocking::lockstep) {
    rt::SimClock clock;
    rt::LockstepExecutor executor(clock);
    for (rt::Task* t : g.tasks) executor.add(*t);
    const rt::Nanos chunk = rt::from_millis(100);
    rt::Nanos t = 0;
    do {
      t += chunk;
      executor.run_until(t);
    } while (!watch(rt::to_seconds(t)));
    if (!options.quiet) rt::print_health_table(std::cout, watched, false);
  } else {
    rt::RealtimeExecutor executor;
    for (rt::Task* t : g.tasks) executor.add(*t);
    const rt::TaskLiveness liveness(watched, kLivenessGrace);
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
    if (!options.quiet) rt::print_health_table(std::cout, watched, executor.degraded());
  }

  if (g.ros && !options.quiet) std::printf("%s\n", g.ros->summary().c_str());
  if (options.on_stopped) options.on_stopped(watched);
  if (options.after_stop) options.after_stop(bus);

  if (!g.sim) {
    referee::Report report;
    report.mission = scenario::mission_name(scenario.mission);
    report.success = mission_succeeded;
    return report;
  }
  g.sim->set_wall_time_s(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
  referee::Report report = g.sim->report();
  if (!options.record_dir.empty()) {
    if (g.escape) {
      // The escape's openings, from its odometry frame (which starts at the start pose) to the map.
      const Pose2 origin = g.sim->world().start_pose();
      const mission::OpeningMemory& openings = g.escape->mission().openings();
      for (int i = 0; i < openings.count(); ++i) {
        const mission::Opening& o = openings[i];
        if (o.sightings < openings.params().confirm_detections) continue;
        record::OpeningMark mark;
        mark.entrance = {transform(origin, o.a), transform(origin, o.b)};
        mark.index = i;
        mark.kind = o.state == mission::OpeningState::dead_end ? record::OpeningMark::Kind::dead_end
                    : o.state == mission::OpeningState::exit   ? record::OpeningMark::Kind::exit
                                                               : record::OpeningMark::Kind::candidate;
        g.sim->add_opening(mark);
      }
    }
    const std::string verdict = report.success ? "success" : "FAILED";
    auto png = g.sim->write_png(options.record_dir + "/run.png", verdict);
    if (!png) std::fprintf(stderr, "picopilot: %s\n", png.error().c_str());
    else if (!options.quiet) std::printf("picture: %s\n", png.value().c_str());
  }
  return report;
}

}  // namespace pp::system
