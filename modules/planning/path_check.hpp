// Is the current path still passable in the latest costmap? Replanning triggers on this (a closed
// door, a box, a person standing still on the route) instead of only on a timer.
#pragma once

#include <cstdint>

#include "msgs/path.hpp"
#include "planning/costmap.hpp"

namespace pp::planning {

struct PathCheck {
  bool blocked = false;
  uint32_t segment = 0;  // the blocked segment: poses[segment] -> poses[segment + 1]
  Vec2 point;            // the first blocked cell's centre
  int door = -1;         // the door blocking it, if the blocked cell is near a closed door
};

// Walks the path from poses[from_index]. Cells the robot is already in the middle of (a leading run
// of lethal cells, as when it starts close to a wall) are skipped; after that, any lethal or
// occupied cell blocks the path.
PathCheck check_path(const msgs::Path& path, const Costmap& costmap, uint32_t from_index = 0) noexcept;
bool path_blocked(const msgs::Path& path, const Costmap& costmap, uint32_t from_index = 0) noexcept;

}  // namespace pp::planning
