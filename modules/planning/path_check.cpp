// Traces every remaining path segment through the costmap.
#include "planning/path_check.hpp"

#include <algorithm>

#include "planning/grid_line.hpp"

namespace pp::planning {

PathCheck check_path(const msgs::Path& path, const Costmap& cm, uint32_t from_index) noexcept {
  PathCheck result;
  const uint32_t n = std::min<uint32_t>(path.count, msgs::Path::kMaxPoses);
  if (n == 0) return result;
  bool leaving = true;  // still inside the leading lethal run
  auto visit_cell = [&](int r, int c, uint32_t seg) {
    const bool bad = cm.cost(r, c) >= kLethal;
    if (leaving) {
      if (!bad) leaving = false;
      return true;
    }
    if (!bad) return true;
    result.blocked = true;
    result.segment = seg;
    result.point = cell_centre(cm.spec(), r, c);
    return false;
  };
  if (n == 1 || from_index + 1 >= n) {
    const Vec2 p = position(path.poses[std::min(from_index, n - 1)]);
    const Cell c = world_to_cell(cm.spec(), p);
    leaving = false;
    visit_cell(c.row, c.col, std::min(from_index, n - 1));
  } else {
    for (uint32_t i = from_index; i + 1 < n && !result.blocked; ++i) {
      trace_line(cm.spec(), position(path.poses[i]), position(path.poses[i + 1]),
                 [&](int r, int c, double) { return visit_cell(r, c, i); });
    }
  }
  if (result.blocked) {
    // A closed door near the blocked cell (within the lethal radius plus a cell) is the cause.
    const int d = cm.door_near(result.point, cm.config().lethal_radius + cm.spec().resolution);
    if (d >= 0 && cm.door_closed(d)) result.door = d;
  }
  return result;
}

bool path_blocked(const msgs::Path& path, const Costmap& costmap, uint32_t from_index) noexcept {
  return check_path(path, costmap, from_index).blocked;
}

}  // namespace pp::planning
