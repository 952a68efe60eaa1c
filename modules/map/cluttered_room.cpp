// Builds a cluttered escape room in its own frame (room [0, a] x [0, b], exit on the east wall,
// the corridor turning up or down), places boxes and start by rejection, then turns and moves the
// whole room. The outline is one loop: from the corridor's open end along its right side into the
// room, round the room (the alcove a notch in one wall), out along the left side, and back round
// the outside.
#include "map/cluttered_room.hpp"

#include <cmath>
#include <string>

#include "map/seeded_draw.hpp"
#include "map/wall_loop.hpp"

namespace pp::map {
namespace {

double round_cm(double v) { return std::round(v * 100.0) / 100.0; }

// A notch of `width` x `depth` in the wall from `from` to `to`, `at` metres from `from`, on the side
// `out` (unit, away from the room): the corners to insert between from and to.
void notch(Vec2 from, Vec2 to, double at, double width, double depth, Vec2 out, std::vector<Vec2>& loop) {
  const Vec2 u = (1.0 / norm(to - from)) * (to - from);
  const Vec2 p0 = from + at * u, p1 = from + (at + width) * u;
  loop.push_back(p0);
  loop.push_back(p0 + depth * out);
  loop.push_back(p1 + depth * out);
  loop.push_back(p1);
}

// The gap between two circles (footprint and box by their circumcircles): a lower bound of their
// true distance, good enough for placing things apart.
double circle_gap(Vec2 p, double rp, Vec2 q, double rq) { return norm(p - q) - rp - rq; }

}  // namespace

// Long on purpose: one room drawn from one random stream, step by step (corridor, room walls, the
// finish line, boxes, start, the final turn and shift); the order of the draws is what makes a seed
// reproducible, and a split would pass the stream and the partial room through every step.
// NOLINTNEXTLINE(readability-function-size)
ClutteredRoom generate_cluttered_room(uint64_t seed) {
  SeededDraw draw(seed);
  ClutteredRoom room;
  const double a = round_cm(draw.uniform(kClutterSideMin, kClutterSideMax));
  const double b = round_cm(draw.uniform(kClutterSideMin, kClutterSideMax));
  const double w = round_cm(draw.uniform(kBendCorridorWidthMin, kBendCorridorWidthMax));
  const double l1 = round_cm(draw.uniform(kFirstLegMin, kFirstLegMax));
  const double l2 = round_cm(draw.uniform(kSecondLegMin, kSecondLegMax));
  const bool up = draw.unit() < 0.5;  // the second leg runs toward +y
  const double g0 = round_cm(draw.uniform(0.0, b - w)), g1 = g0 + w, gc = 0.5 * (g0 + g1);
  const int alcove_wall = draw.index(3);  // 0 south, 1 west, 2 north
  const double alcove_wall_length = alcove_wall == 1 ? b : a;
  const double alcove_at = round_cm(draw.uniform(0.5, alcove_wall_length - 0.5 - kAlcoveWidth));
  room.room_width = a;
  room.room_height = b;
  room.corridor_width = w;
  room.first_leg = l1;
  room.second_leg = l2;
  // Looking east into the corridor, +y is on the left.
  room.turns_left = up;

  const double t = 0.2;  // wall thickness
  const double s = up ? 1.0 : -1.0;
  const double hw = 0.5 * w;
  const double bend_x = a + l1;
  const double end_y = gc + s * (l2 + kOpenBeyondFinish);
  // The corridor's side walls: the one on the inside of the bend turns at bend_x - hw, the outer
  // one at bend_x + hw; for a downward turn the right (low-y) side is the inner one.
  const double right_inner_x = up ? bend_x + hw : bend_x - hw;
  const double left_inner_x = up ? bend_x - hw : bend_x + hw;
  const double right_outer_x = up ? bend_x + hw + t : bend_x - hw - t;
  const double left_outer_x = up ? bend_x - hw - t : bend_x + hw + t;

  std::vector<Vec2> loop;
  loop.push_back({right_inner_x, end_y});
  loop.push_back({right_inner_x, g0});
  loop.push_back({a, g0});
  // Inside the room, clockwise from the exit's lower side: east (lower part), south, west, north.
  const Vec2 corners[4] = {{a, 0.0}, {0.0, 0.0}, {0.0, b}, {a, b}};
  const Vec2 outs[3] = {{0.0, -1.0}, {-1.0, 0.0}, {0.0, 1.0}};
  loop.push_back(corners[0]);
  for (int k = 0; k < 3; ++k) {
    if (k == alcove_wall) notch(corners[k], corners[k + 1], alcove_at, kAlcoveWidth, kAlcoveDepth, outs[k], loop);
    loop.push_back(corners[k + 1]);
  }
  loop.push_back({a, g1});
  loop.push_back({left_inner_x, g1});
  loop.push_back({left_inner_x, end_y});
  // The wall's end cap, then back along the outside, counter-clockwise.
  loop.push_back({left_outer_x, end_y});
  loop.push_back({left_outer_x, g1 + t});
  loop.push_back({a + t, g1 + t});
  const Vec2 outer[4] = {{a + t, b + t}, {-t, b + t}, {-t, -t}, {a + t, -t}};
  loop.push_back(outer[0]);
  for (int k = 2; k >= 0; --k) {
    // outer[2 - k] -> outer[3 - k] runs along room wall k backwards (north, west, south).
    const Vec2 from = outer[2 - k], to = outer[3 - k];
    if (k == alcove_wall) {
      const double len = alcove_wall == 1 ? b : a;
      notch(from, to, (len - alcove_at - kAlcoveWidth), kAlcoveWidth + 2.0 * t, kAlcoveDepth, outs[k], loop);
    }
    loop.push_back(to);
  }
  loop.push_back({a + t, g0 - t});
  loop.push_back({right_outer_x, g0 - t});
  loop.push_back({right_outer_x, end_y});

  // The finish line across the second leg, l2 beyond the bend's centre line.
  const double fy = gc + s * l2;
  const Segment finish{{bend_x - hw, fy}, {bend_x + hw, fy}};
  Vec2 alcove_mid;
  {
    const Vec2 u = (1.0 / norm(corners[alcove_wall + 1] - corners[alcove_wall])) *
                   (corners[alcove_wall + 1] - corners[alcove_wall]);
    alcove_mid = corners[alcove_wall] + (alcove_at + 0.5 * kAlcoveWidth) * u;
  }

  // Boxes: well inside the room (0.9 m from the walls: a passage of 0.7 m at least beside them),
  // 1.3 m apart, and clear of the exit's and the alcove's approach.
  const double box_r = 0.5 * kBoxSide * std::sqrt(2.0);
  const Vec2 entrance{a, gc};
  std::vector<Pose2> boxes;
  for (int tries = 0; boxes.size() < 2 && tries < 1000; ++tries) {
    const Vec2 c{draw.uniform(0.9, a - 0.9), draw.uniform(0.9, b - 0.9)};
    const double heading = draw.uniform(-kPi, kPi);
    if (norm(c - entrance) < 1.6 || norm(c - alcove_mid) < 1.4) continue;
    bool apart = true;
    for (const Pose2& o : boxes) apart = apart && norm(c - position(o)) >= 1.3;
    if (apart) boxes.push_back({c.x, c.y, heading});
  }
  // Start: anywhere clear of walls and boxes.
  Pose2 start{0.5 * a, 0.5 * b, 0.0};
  for (int tries = 0; tries < 1000; ++tries) {
    const double theta = draw.uniform(-kPi, kPi);
    const double c = std::abs(std::cos(theta)), sn = std::abs(std::sin(theta));
    const double half_x = 0.10 * c + 0.20 * sn, half_y = 0.10 * sn + 0.20 * c;
    const double m = kClutterStartClearance;
    const Vec2 p{draw.uniform(half_x + m, a - half_x - m), draw.uniform(half_y + m, b - half_y - m)};
    bool clear = true;
    for (const Pose2& o : boxes) clear = clear && circle_gap(p, 0.224, position(o), box_r) >= m;
    if (clear) {
      start = {p.x, p.y, theta};
      break;
    }
  }

  // Turn and move the room anywhere (the map stays well within the map format's 100 m).
  const Pose2 place{draw.uniform(-20.0, 20.0), draw.uniform(-20.0, 20.0), draw.uniform(-kPi, kPi)};
  room.placement = place;
  for (Vec2& p : loop) p = transform(place, p);
  room.map = map_from_loop(loop, "generated cluttered escape room, seed " + std::to_string(seed));
  room.finish_line = {transform(place, finish.a), transform(place, finish.b)};
  room.start = compose(place, start);
  for (const Pose2& o : boxes) room.boxes.push_back(compose(place, o));
  room.alcove_mid = transform(place, alcove_mid);
  room.bend = transform(place, {bend_x, gc});
  return room;
}

}  // namespace pp::map
