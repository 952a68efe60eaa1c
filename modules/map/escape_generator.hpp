// Random escape rooms within the course's rules (pico-facts.md), reproducible from a seed on any
// standard library: a rectangular room with one exit corridor, a finish line and a start pose.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "map/map.hpp"

namespace pp::map {

enum class ExitWall { east, north, west, south };  // the room wall the corridor leaves from

struct GeneratedRoom {
  // Walls only (no cabinets, doors or start area): the outline of 0.2 m thick walls around the
  // room and along both sides of the corridor, which is open at its far end.
  Map map;
  Segment finish_line;     // across the corridor, kFinishDistance beyond the room's inner wall face
  Pose2 start;             // footprint at least kStartClearance from every room wall
  double room_width = 0;   // interior x extent; the room's interior is [0, width] x [0, height]
  double room_height = 0;  // interior y extent
  ExitWall exit_wall = ExitWall::east;
  double exit_offset = 0;  // from the wall's lower end (min x or min y) to the corridor's near side
  double corridor_width = 0;
  double corridor_length = 0;  // from the room's inner wall face to the open end
};

constexpr double kWallThickness = 0.2;
constexpr double kRoomSideMin = 3.0, kRoomSideMax = 6.0;
constexpr double kCorridorWidthMin = 0.5, kCorridorWidthMax = 1.5;
constexpr double kCorridorLengthMin = 3.5, kCorridorLengthMax = 5.0;
constexpr double kFinishDistance = 3.0;
constexpr double kStartClearance = 0.3;

// Same seed, same room, on every platform: std::mt19937_64 (whose output the standard fixes) and
// an own mapping to [0, 1). Sizes are rounded to 1 cm, the start pose is not.
GeneratedRoom generate_escape_room(uint64_t seed);

}  // namespace pp::map
