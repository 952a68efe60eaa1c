// How each module's parameters are read from config/picopilot.yaml: one read_section per module
// parameter type, found by the config reader through argument-dependent lookup.
#pragma once

#include "config/config.hpp"
#include "control/local_planner.hpp"
#include "control/recovery_supervisor.hpp"
#include "control/twist.hpp"
#include "localization/localization_params.hpp"
#include "mission/escape_mission.hpp"
#include "mission/hospital_mission.hpp"
#include "mission/wall_follower.hpp"
#include "nodes/control_node.hpp"
#include "nodes/planning_node.hpp"
#include "obstacles/door_monitor.hpp"
#include "obstacles/obstacle_tracker.hpp"
#include "planning/costmap.hpp"
#include "planning/global_planner.hpp"
#include "safety/safety_params.hpp"
#include "sensing/odometry_interpreter.hpp"
#include "sensing/scan_interpreter.hpp"
#include "sim/params.hpp"

namespace pp::safety {
void read_section(config::Node& n, SafetyParams& p);
}
namespace pp::sim {
void read_section(config::Node& n, SimParams& p);
}
namespace pp::localization {
void read_section(config::Node& n, LocalizationParams& p);
}
namespace pp::mission {
void read_section(config::Node& n, EscapeConfig& p);
void read_section(config::Node& n, GapParams& p);
void read_section(config::Node& n, CorridorParams& p);
void read_section(config::Node& n, FreeDirectionParams& p);
void read_section(config::Node& n, ClearanceParams& p);
void read_section(config::Node& n, WallFollowParams& p);
void read_section(config::Node& n, HospitalConfig& p);
}  // namespace pp::mission
namespace pp::sensing {
void read_section(config::Node& n, ScanParams& p);
void read_section(config::Node& n, OdometryParams& p);
}  // namespace pp::sensing
namespace pp::obstacles {
void read_section(config::Node& n, TrackerParams& p);
void read_section(config::Node& n, DoorParams& p);
}  // namespace pp::obstacles
namespace pp::planning {
void read_section(config::Node& n, CostmapConfig& p);
void read_section(config::Node& n, PlannerConfig& p);
}  // namespace pp::planning
namespace pp::control {
// The local planner's and the recovery supervisor's limits come from one "control.limits".
void read_section(config::Node& n, MotionLimits& p);
void read_section(config::Node& n, LocalPlannerConfig& p);
void read_section(config::Node& n, RecoveryConfig& p);
}  // namespace pp::control
namespace pp::nodes {
void read_section(config::Node& n, PlanningNodeConfig& p);
void read_section(config::Node& n, ControlNodeConfig& p);
}  // namespace pp::nodes
