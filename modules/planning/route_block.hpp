// Closing a route where the robot found it blocked, so the next plan takes another one: the
// recovery supervisor's "replan with another route" step. A door near the blocked point is closed
// (the laser reopens it once beams pass through the doorway, and the planning node reopens the
// doors when there is no route at all with them closed: a person in the only doorway to the goal
// is no reason to wait for a route that never comes); elsewhere a keep-out disc is put in the
// obstacle layer for a while (a person or a box may still move away).
#pragma once

#include "core/geometry.hpp"
#include "planning/costmap.hpp"

namespace pp::planning {

struct RouteBlockConfig {
  double door_radius = 0.6;     // m: a door this close to the point is the blocker
  double keepout_radius = 0.3;  // m
  double keepout_s = 30.0;      // s the keep-out disc lasts
};

// Returns the closed door's index, or -1 when a keep-out disc was used. Call update() afterwards.
int block_route_at(Costmap& costmap, Vec2 point, double now_s, const RouteBlockConfig& config = {}) noexcept;

}  // namespace pp::planning
