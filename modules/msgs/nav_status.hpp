// How navigation (control) is doing with the current NavGoal, for the mission's state machine.
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

enum class NavState : uint8_t { idle, driving, final_approach, arrived, blocked, recovering, no_route };

struct NavStatus {
  Header header;
  uint64_t goal_id = 0;
  NavState state = NavState::idle;
  double distance_to_goal = 0.0;  // m, along the path when one exists
  double heading_error = 0.0;     // rad, at the goal
  uint32_t recoveries = 0;        // recovery behaviours run for this goal
  // Requests of the recovery ladder to planning, acted on once per new request_seq.
  uint32_t request_seq = 0;
  bool clear_obstacles = false;      // forget the costmap's obstacle layer
  bool request_alternative = false;  // block the route at (block_x, block_y) and replan
  double block_x = 0.0;
  double block_y = 0.0;
};

}  // namespace pp::msgs
