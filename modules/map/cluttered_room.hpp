// Escape rooms a little less tidy than generate_escape_room's (issue 18), reproducible from a seed:
// a rectangular room 3.5-6 m a side, turned and moved anywhere, with an alcove in another wall that
// looks like an exit from afar (0.7 m wide, 0.45 m deep), two 0.4 m boxes standing in the room, and
// an exit corridor 0.6-1.2 m wide that runs 1.5-2.5 m out and then turns 90 degrees for another
// 2-3 m to the finish line (open 1 m beyond it).
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "map/map.hpp"

namespace pp::map {

struct ClutteredRoom {
  // Walls only: one closed outline of 0.2 m thick walls (room, alcove and the corridor's sides,
  // open at the corridor's far end). The boxes are not walls: the scenario places them.
  Map map;
  Segment finish_line;       // across the corridor's second leg
  Pose2 start;               // footprint at least kClutterStartClearance from every wall and box
  std::vector<Pose2> boxes;  // centres and headings of the kBoxSide boxes, map frame
  Pose2 placement;           // the room frame in the map: its interior is [0, width] x [0, height]
  double room_width = 0;
  double room_height = 0;
  double corridor_width = 0;
  double first_leg = 0;     // from the room's inner wall face to the bend's centre line
  double second_leg = 0;    // from the bend's centre line to the finish line
  bool turns_left = false;  // seen from the room, looking into the corridor
  Vec2 alcove_mid;          // the alcove's opening, middle, map frame
  Vec2 bend;                // the corridor's centre line at the bend, map frame
};

constexpr double kClutterSideMin = 3.5, kClutterSideMax = 6.0;
constexpr double kBendCorridorWidthMin = 0.6, kBendCorridorWidthMax = 1.2;
constexpr double kFirstLegMin = 1.5, kFirstLegMax = 2.5;
constexpr double kSecondLegMin = 2.0, kSecondLegMax = 3.0;
constexpr double kOpenBeyondFinish = 1.0;
constexpr double kAlcoveWidth = 0.7, kAlcoveDepth = 0.45;
constexpr double kBoxSide = 0.4;
constexpr double kClutterStartClearance = 0.3;

ClutteredRoom generate_cluttered_room(uint64_t seed);

}  // namespace pp::map
