// Compute time of one cycle of each hot module, without the bus or threads: a localization
// update, a global plan, a local planner cycle, a safety cycle (and the safety monitor's reaction
// from a scan's arrival to the gated command). Wall time of the calling thread, and where the
// machine is shared also its CPU time (wall time includes preemption, CPU time does not).
#pragma once

#include <cstddef>
#include <string>

#include "bench/section.hpp"

namespace pp::bench {

struct ModuleOptions {
  std::size_t samples = 2000;      // per case (localization unconverged: a quarter; control: up to 10 runs)
  int plan_repetitions = 20;       // per place pair
  std::string hospital_map;        // maps/hospital.json
  std::string hospital_grid_map;   // maps/hospital_grid.yaml: the same hospital as a map_server grid
  std::string hospital_grid_side;  // its side file (cabinets, doors, start area)
  bool realtime = true;            // run_modules: on SCHED_FIFO `priority` (less preemption), else as is
  int priority = 70;
};

// Four scenes from open space to the worst case (a curve blocked by a post: every fallback swept).
Section run_safety_cycle(const ModuleOptions& options);
// The tests' L-shaped room, the hospital and its grid version: converged and moving, converged and
// still, unconverged.
Section run_localization_cycle(const ModuleOptions& options);
// Cross-map plans at 5 cm between the start area and every cabinet; all doors closed; costmap;
// on the JSON hospital and on its grid version.
Section run_planning_cycle(const ModuleOptions& options);
// LocalPlanner::step closed loop from a hallway through a door to a cabinet, and a corridor 8 cm
// wider than the body on each side; RecoverySupervisor::step and ScanMemory update.
Section run_control_cycle(const ModuleOptions& options);

// All four in one section (series keys prefixed by the module).
Section run_modules(const ModuleOptions& options, const Progress& progress);

}  // namespace pp::bench
