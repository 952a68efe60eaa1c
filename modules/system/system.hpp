// A whole run: builds the node graph for a scenario (simulator, safety monitor, and either the full
// controller pipeline or a teleop request), runs it in lockstep or in real time, and returns the
// referee's report. The app's subcommands are thin layers over run_scenario().
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/result.hpp"
#include "localization/localization_params.hpp"
#include "mission/escape_mission.hpp"
#include "mission/hospital_mission.hpp"
#include "nodes/control_node.hpp"
#include "nodes/planning_node.hpp"
#include "nodes/teleop_node.hpp"
#include "obstacles/obstacle_tracker.hpp"
#include "referee/report.hpp"
#include "ros_link/robot_profile.hpp"
#include "rt/bus.hpp"
#include "safety/safety_params.hpp"
#include "scenario/scenario.hpp"
#include "sensing/odometry_interpreter.hpp"
#include "sensing/scan_interpreter.hpp"
#include "sim/params.hpp"
#include "system/task_specs.hpp"

namespace pp::system {

enum class Clocking { lockstep, realtime };

// Which part of the node graph this process runs. `all`: everything in one process (the default).
// The two-process setup of the robot computer (config/systemd) splits it so that a crash of the
// controller cannot take the safety monitor down: `base` runs the base (the simulator), the
// safety monitor and the referee; `controller` runs sensing, perception, planning, control and
// the mission. Both need an external RouDi and the real clock.
enum class Part { all, base, controller };

// What the base is: the built-in simulator (the scenario's world, judged by the referee), or the
// robot over ROS 1 (modules/ros_link; its referee, if any, is wherever the robot is simulated).
enum class BaseKind { sim, ros };

// The safety monitor's defaults for PICO: the commanded limits sit 0.6 % below the robot's limits
// because real wheels (and the simulated ones) turn up to 0.2 % faster than commanded per wheel,
// and the limits hold for the true motion, not only for the command.
safety::SafetyParams pico_safety_params();

// Sensing's defaults for PICO: out of the escape corridor's open end most beams return nothing,
// which is open space, not a broken laser; a scan needs only a few returns to be usable.
sensing::ScanParams pico_scan_params();

// The hospital mission's defaults for PICO: turning at 0.8 rad/s while localizing shows the laser
// the whole start area within 4 s (at 0.4 rad/s a start facing a wall took 6 s to converge).
mission::HospitalConfig pico_hospital_config();

// Control's defaults for PICO: the local planner keeps 8 cm from every laser point, so that laser
// noise (about 1 cm) and objects that move toward the robot leave the true clearance above 5 cm.
nodes::ControlNodeConfig pico_control_config();

// Every module's parameters, as the configuration file sets them.
struct Parameters {
  TaskSpecs tasks;
  sim::SimParams sim;
  safety::SafetyParams safety = pico_safety_params();
  sensing::ScanParams scan = pico_scan_params();
  sensing::OdometryParams odometry;
  localization::LocalizationParams localization;
  obstacles::TrackerParams tracker;
  mission::EscapeConfig escape;
  mission::HospitalConfig hospital = pico_hospital_config();
  nodes::PlanningNodeConfig planning;
  nodes::ControlNodeConfig control = pico_control_config();
};

struct RunOptions {
  Clocking clocking = Clocking::lockstep;
  Part part = Part::all;
  BaseKind base = BaseKind::sim;
  ros_link::RobotProfile robot;                // base ros: the robot's topics, frames, limits and link timeouts
  std::optional<nodes::TeleopCommand> teleop;  // drive: this request instead of the controller
  // `picopilot sim`: no built-in controller; another process (an emc program) publishes
  // control/cmd. Perception still runs (the safety monitor needs Obstacles), localized from the
  // scenario's start pose as for teleop.
  bool external_controller = false;
  std::optional<mission::EscapeStrategy> escape_strategy;  // overrides the configuration's
  // Called on the main thread with the run's bus just before the clock starts and just after it
  // stopped (before the report). `picopilot sim` waits there for the program to connect, and
  // tells it the run ended and lets it disconnect before the bus goes.
  std::function<void(rt::Bus&)> before_start;
  std::function<void(rt::Bus&)> after_stop;
  // Called on the main thread at every look at the run (each 0.1 s simulated in lockstep, 50 ms in
  // real time) with the run's time in s: tests drain their own subscribers here (tests/fault).
  std::function<void(double t)> on_watch;
  // Called on the main thread once the clock stopped (before after_stop) with every task of the
  // run, health included, while they still exist: their statistics (cycles, deadline misses,
  // wake-up and execution histograms, scheduling) for callers that judge timing (tests/stress).
  std::function<void(const std::vector<const rt::Task*>& tasks)> on_stopped;
  double settle_s = 1.5;   // drive: keep running this long after the request
  std::string record_dir;  // PNG (and video) of the run go here; empty: none
  bool video = false;
  bool view = false;
  bool quiet = false;              // no progress lines
  double progress_period_s = 5.0;  // simulated seconds between progress lines
};

// Runs until the mission ends, the teleop request is over, the time limit, or interrupt(). The bus
// is started once per process (iceoryx has one runtime per process) and may serve several runs.
// In real time it tells systemd READY=1 once every task has run, and WATCHDOG=1 at every look while
// every task keeps cycling (rt/service_notify.hpp; nothing happens outside a systemd service).
// Part::controller and BaseKind::ros have no referee: the report holds only the mission and whether
// it succeeded. BaseKind::ros needs the real clock and a ROS master (ROS_MASTER_URI).
Result<referee::Report> run_scenario(rt::Bus& bus, const scenario::Scenario& scenario, const map::Map& map,
                                     const Parameters& parameters, const RunOptions& options);

// Ends a running run_scenario cleanly (async-signal-safe: sets a flag).
void interrupt() noexcept;

}  // namespace pp::system
