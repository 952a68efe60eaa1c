// picopilot's whole configuration: one section per module, read from config/picopilot.yaml.
// A module adds its section here with one member and one line in read_section (app_config.cpp);
// its read_section(config::Node&, ItsParams&) is in config_sections.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "config/base_params.hpp"
#include "config/bus_params.hpp"
#include "config/health_params.hpp"
#include "config/robot_limits.hpp"
#include "config/thread_params.hpp"
#include "core/result.hpp"
#include "rt/task.hpp"
#include "system/system.hpp"

namespace pp::app {

// Every task any subcommand runs; each needs an entry under "threads".
const std::vector<std::string>& thread_names();
// Their compiled timing (system::TaskSpecs and the demo's), which the file's entries replace.
config::ThreadsConfig default_threads();

struct AppConfig {
  config::RobotLimits robot;
  config::ThreadsConfig threads = default_threads();
  config::BaseParams base;
  config::BusParams bus;
  config::HealthParams health;
  safety::SafetyParams safety = system::pico_safety_params();
  sim::SimParams sim;
  localization::LocalizationParams localization;
  mission::EscapeConfig escape;
  // "sensing" holds two mappings: scan and odometry.
  sensing::ScanParams scan = system::pico_scan_params();
  sensing::OdometryParams odometry;
  obstacles::TrackerParams tracker;  // "obstacles"
  nodes::PlanningNodeConfig planning;
  nodes::ControlNodeConfig control = system::pico_control_config();
  mission::HospitalConfig hospital = system::pico_hospital_config();
};

void read_section(config::Node& root, AppConfig& config);

// Reads and validates the file; the Error names file, line, key and allowed values.
Result<AppConfig> load_app_config(const std::string& path);
// config/picopilot.yaml in the current directory if it exists, else the installed or the source
// tree's (data_paths.hpp).
std::string default_config_path();
// The task's timing contract from its "threads" entry (name must be one of thread_names()).
rt::TaskSpec task_spec(const AppConfig& config, const std::string& name);
// Every module's parameters for a run, from the configuration.
system::Parameters system_parameters(const AppConfig& config);

// The grids a run builds over the map (localization's likelihood field, the obstacle tracker's
// distance grid, the planner's costmap) stay below kMaxGridCells each: a fine resolution on a large
// map is refused at start-up, naming the key, its value and the map, instead of a run that asks
// for gigabytes. Nothing when every grid fits.
constexpr double kMaxGridCells = 1.5e8;  // the largest map (200 m) at the shipped 2 cm still fits
std::optional<Error> check_grids(const map::Map& map, const system::Parameters& parameters);

}  // namespace pp::app
