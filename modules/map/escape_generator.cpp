// Builds a random escape room: draws the sizes, lays the room out with the exit on the east wall,
// then turns it so the exit lands on the drawn wall. The wall outline is one closed loop that runs
// along the room's inside, out along the corridor, and back around the outside.
#include "map/escape_generator.hpp"

#include <cmath>
#include <string>

#include "map/seeded_draw.hpp"
#include "map/wall_loop.hpp"

namespace pp::map {
namespace {

double round_cm(double v) { return std::round(v * 100.0) / 100.0; }

}  // namespace

GeneratedRoom generate_escape_room(uint64_t seed) {
  SeededDraw draw(seed);
  GeneratedRoom room;
  room.room_width = round_cm(draw.uniform(kRoomSideMin, kRoomSideMax));
  room.room_height = round_cm(draw.uniform(kRoomSideMin, kRoomSideMax));
  room.exit_wall = static_cast<ExitWall>(draw.index(4));
  room.corridor_width = round_cm(draw.uniform(kCorridorWidthMin, kCorridorWidthMax));
  const bool along_y = room.exit_wall == ExitWall::east || room.exit_wall == ExitWall::west;
  const double wall_length = along_y ? room.room_height : room.room_width;
  room.exit_offset = round_cm(draw.uniform(0.0, wall_length - room.corridor_width));
  room.corridor_length = round_cm(draw.uniform(kCorridorLengthMin, kCorridorLengthMax));

  // Canonical layout: room [0, a] x [0, b], corridor leaving the east wall between y = g0 and g1.
  const double a = along_y ? room.room_width : room.room_height;
  const double b = wall_length;
  // Turning by +-90 or 180 degrees mirrors the wall for north and west, so measure from the other end.
  const bool mirrored = room.exit_wall == ExitWall::north || room.exit_wall == ExitWall::west;
  const double g0 = mirrored ? b - room.corridor_width - room.exit_offset : room.exit_offset;
  const double g1 = g0 + room.corridor_width;
  const double t = kWallThickness, end = a + room.corridor_length;
  const std::vector<Vec2> canonical = {
      {end, g0}, {a, g0},     {a, 0.0},        {0.0, 0.0},      {0.0, b},       {a, b},
      {a, g1},   {end, g1},   {end, g1 + t},   {a + t, g1 + t}, {a + t, b + t}, {-t, b + t},
      {-t, -t},  {a + t, -t}, {a + t, g0 - t}, {end, g0 - t},
  };
  // Turn the canonical layout so the exit lands on the drawn wall, keeping the room at [0,W]x[0,H].
  auto place = [&](Vec2 p) -> Vec2 {
    switch (room.exit_wall) {
      case ExitWall::east:
        return p;
      case ExitWall::north:
        return {b - p.y, p.x};  // +90 deg, then shift x by b
      case ExitWall::west:
        return {a - p.x, b - p.y};  // 180 deg
      case ExitWall::south:
        return {p.y, a - p.x};  // -90 deg, then shift y by a
    }
    return p;
  };
  std::vector<Vec2> loop;
  for (const Vec2& p : canonical) loop.push_back(place(p));
  // Every side of the loop is a wall face; the corridor's open end is the one gap between
  // (end, g0) and (end, g1), which the loop never crosses.
  room.map = map_from_loop(loop, "generated escape room, seed " + std::to_string(seed));
  const Vec2 f0 = place({a + kFinishDistance, g0}), f1 = place({a + kFinishDistance, g1});
  room.finish_line = {f0, f1};

  // Start: heading first, then the position range that keeps the turned footprint clear of the walls.
  const double theta = draw.uniform(-kPi, kPi);
  const double c = std::abs(std::cos(theta)), s = std::abs(std::sin(theta));
  const double half_x = 0.10 * c + 0.20 * s, half_y = 0.10 * s + 0.20 * c;
  const double m = kStartClearance;
  const double x = draw.uniform(half_x + m, room.room_width - half_x - m);
  const double y = draw.uniform(half_y + m, room.room_height - half_y - m);
  room.start = {x, y, theta};
  return room;
}

}  // namespace pp::map
