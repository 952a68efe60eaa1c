// Building a run's graph: the base, the controller's nodes for the mission, the safety monitor
// bound to the base, and the task list.
#include "system/graph.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "ros_link/ros_session.hpp"

namespace pp::system {
namespace {

// Command-request watchdog for an outside program: course programs often loop at 10 Hz.
constexpr double kExternalCommandMaxAge = 0.3;
// How long a run with base ros waits for the ROS master before it gives up.
constexpr double kMasterWaitS = 10.0;

// An axis-aligned square of half-side h around p, as a start-area polygon.
map::Polygon square_around(const Pose2& p, double h) {
  const Vec2 a{p.x - h, p.y - h}, b{p.x + h, p.y - h}, c{p.x + h, p.y + h}, d{p.x - h, p.y + h};
  return map::Polygon{{{a, b}, {b, c}, {c, d}, {d, a}}};
}

// The simulated base with the scenario's world, and its recorder when the run is recorded.
Result<std::unique_ptr<nodes::SimNode>> make_sim(rt::Bus& bus, const map::Map& map, const scenario::Scenario& scenario,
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

// The simulator or the robot over ROS (which may lower the safety monitor's limits to the robot's).
std::optional<Error> add_base(Graph& g, rt::Bus& bus, const scenario::Scenario& scenario, const map::Map& map,
                              const Parameters& parameters, const RunOptions& options,
                              safety::SafetyParams& safety_params) {
  const TaskSpecs& specs = parameters.tasks;
  const bool ros_base = options.base == BaseKind::ros;
  if (ros_base) {
    auto ros = ros_link::start_ros("picopilot", kMasterWaitS);
    if (!ros) return Error{ros.error()};
    g.ros = std::make_unique<ros_link::RosBase>(bus, options.robot, specs.ros_link);
    g.ros_watch = std::make_unique<ros_link::RosWatch>(
        bus, options.robot, scenario.mission == scenario::Mission::hospital ? &map : nullptr);
    safety_params.max_speed = std::min(safety_params.max_speed, options.robot.max_speed);
    safety_params.max_turn = std::min(safety_params.max_turn, options.robot.max_turn_rate);
  } else {
    auto sim = make_sim(bus, map, scenario, parameters, options);
    if (!sim) return Error{sim.error()};
    g.sim = std::move(*sim);
  }

  return std::nullopt;
}

// Sensing and what the mission needs: the escape from the laser alone, or localization and
// obstacles (teleop, an outside program) and for the hospital planning, control and the mission.
// Sets the threads the safety monitor watches.
std::optional<Error> add_controller(Graph& g, rt::Bus& bus, const scenario::Scenario& scenario, const map::Map& map,
                                    const Parameters& parameters, const RunOptions& options, bool controller,
                                    safety::SafetyParams& safety_params) {
  const TaskSpecs& specs = parameters.tasks;
  if (controller) {
    g.sensing = std::make_unique<nodes::SensingNode>(bus, specs.sensing, parameters.scan, parameters.odometry);
  }
  if (!options.teleop && !options.external_controller && scenario.mission == scenario::Mission::escape) {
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
        if (controller)
          g.teleop = std::make_unique<nodes::TeleopNode>(
              bus, specs.teleop, nodes::with_controller_faults(*options.teleop, scenario.faults));
      }
      if (!scenario.random_start) g.localization_map.start_area = square_around(scenario.start, 0.15);
    }
    if (controller) {
      g.localization = std::make_unique<nodes::LocalizationNode>(bus, specs.localization, g.localization_map,
                                                                 parameters.localization);
      g.obstacles =
          std::make_unique<nodes::ObstacleNode>(bus, specs.obstacles, map, parameters.scan, parameters.tracker);
    }
    if (!options.teleop && !options.external_controller && scenario.mission == scenario::Mission::hospital) {
      auto mission = mission::HospitalMission::create(map, scenario.cabinets, parameters.hospital);
      if (!mission) return Error{scenario.source + ": " + mission.error()};
      safety_params.watched_threads = {specs.localization.name, specs.control.name, specs.mission.name};
      if (controller) {
        g.planning = std::make_unique<nodes::PlanningNode>(bus, specs.planning, map, parameters.planning);
        nodes::ControlNodeConfig control = parameters.control;
        control.people_speed = parameters.tracker.dynamic_speed;
        g.control = std::make_unique<nodes::ControlNode>(bus, specs.control, map, control);
        g.hospital = std::make_unique<nodes::HospitalNode>(bus, specs.mission, std::move(*mission), parameters.scan);
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::string title_of(const scenario::Scenario& s) {
  std::string t = scenario::mission_name(s.mission);
  if (!s.cabinets.empty()) {
    t += "  cabinets";
    for (int c : s.cabinets) t += " " + std::to_string(c);
  }
  t += "  seed " + std::to_string(s.seed) + "  " + std::filesystem::path(s.source).filename().string();
  return t;
}

Result<std::unique_ptr<Graph>> build_graph(rt::Bus& bus, const scenario::Scenario& scenario, const map::Map& map,
                                           const Parameters& parameters, const RunOptions& options) {
  const bool base = options.part != Part::controller;  // simulator, safety, referee
  const bool controller = options.part != Part::base;  // everything that decides
  auto graph = std::make_unique<Graph>();
  Graph& g = *graph;
  g.localization_map = map;
  safety::SafetyParams safety_params = parameters.safety;
  if (base) {
    if (auto e = add_base(g, bus, scenario, map, parameters, options, safety_params)) return *e;
  }
  if (auto e = add_controller(g, bus, scenario, map, parameters, options, controller, safety_params)) return *e;
  // An outside program (an emc program) sends its base references at its own rate, often 10 Hz.
  if (options.external_controller)
    safety_params.command_max_age = std::max(safety_params.command_max_age, kExternalCommandMaxAge);
  if (base) g.safety = std::make_unique<nodes::SafetyNode>(bus, parameters.tasks.safety, safety_params);
  if (g.sim) nodes::bind_base(*g.sim, *g.safety);
  if (g.ros) nodes::bind_base(*g.ros, *g.safety);

  if (g.sim) g.tasks = {&g.sim->base_task(), &g.sim->sensor_task(), g.safety.get()};
  if (g.ros) g.tasks = {&g.ros->link_task(), g.safety.get()};
  for (rt::Task* t :
       std::initializer_list<rt::Task*>{g.teleop.get(), g.escape.get(), g.sensing.get(), g.localization.get(),
                                        g.obstacles.get(), g.planning.get(), g.control.get(), g.hospital.get()}) {
    if (t != nullptr) g.tasks.push_back(t);
  }
  g.watched.assign(g.tasks.begin(), g.tasks.end());
  g.health = std::make_unique<rt::HealthPublisher>(bus, parameters.tasks.health, g.watched);
  g.tasks.push_back(g.health.get());
  g.watched.push_back(g.health.get());
  return graph;
}

}  // namespace pp::system
