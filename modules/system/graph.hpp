// The graph of one run: the nodes the scenario's mission and the run's part need (base, safety
// monitor, sensing, localization, obstacles, planning, control, mission), built and wired before
// any task starts, and the list of tasks an executor runs. Internal to modules/system.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "map/map.hpp"
#include "nodes/control_node.hpp"
#include "nodes/escape_node.hpp"
#include "nodes/hospital_node.hpp"
#include "nodes/localization_node.hpp"
#include "nodes/obstacle_node.hpp"
#include "nodes/planning_node.hpp"
#include "nodes/safety_node.hpp"
#include "nodes/sensing_node.hpp"
#include "nodes/sim_node.hpp"
#include "nodes/teleop_node.hpp"
#include "ros_link/ros_base.hpp"
#include "ros_link/ros_watch.hpp"
#include "rt/health.hpp"
#include "system/system.hpp"

namespace pp::system {

struct Graph {
  // Localization's copy of the map (teleop narrows its start area); before the nodes: outlives them.
  map::Map localization_map;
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
  std::vector<rt::Task*> tasks;          // what the executor runs, the health publisher last
  std::vector<const rt::Task*> watched;  // the same, for the health table and systemd's watchdog
};

// Everything allocates here (maps, filters, costmaps, iceoryx ports); errors name the scenario.
// Not movable once built: nodes hold references into it.
Result<std::unique_ptr<Graph>> build_graph(rt::Bus& bus, const scenario::Scenario& scenario, const map::Map& map,
                                           const Parameters& parameters, const RunOptions& options);

// "hospital  cabinets 1 3 6  seed 3  hospital_demo.yaml": the run's title line.
std::string title_of(const scenario::Scenario& s);

}  // namespace pp::system
