// Door first, keep-out disc otherwise.
#include "planning/route_block.hpp"

namespace pp::planning {

int block_route_at(Costmap& costmap, Vec2 point, double now_s, const RouteBlockConfig& config) noexcept {
  const int door = costmap.door_near(point, config.door_radius);
  if (door >= 0) {
    costmap.set_door_closed(door, true);
    return door;
  }
  costmap.mark_disc(point, config.keepout_radius, now_s + config.keepout_s);
  return -1;
}

}  // namespace pp::planning
