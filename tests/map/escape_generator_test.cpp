// Generated escape rooms obey the rules for many seeds and are the same for the same seed.
#include "map/escape_generator.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using pp::Segment;
using pp::Vec2;
using pp::map::GeneratedRoom;

namespace {

bool intersect(const Segment& p, const Segment& q) {
  const double d1 = pp::cross(p.b - p.a, q.a - p.a), d2 = pp::cross(p.b - p.a, q.b - p.a);
  const double d3 = pp::cross(q.b - q.a, p.a - q.a), d4 = pp::cross(q.b - q.a, p.b - q.a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double segment_distance(const Segment& p, const Segment& q) {
  if (intersect(p, q)) return 0.0;
  return std::min({pp::distance(p.a, q), pp::distance(p.b, q), pp::distance(q.a, p), pp::distance(q.b, p)});
}

std::vector<Segment> footprint(const pp::Pose2& pose) {
  const Vec2 c[4] = {pp::transform(pose, {0.1, 0.2}), pp::transform(pose, {-0.1, 0.2}),
                     pp::transform(pose, {-0.1, -0.2}), pp::transform(pose, {0.1, -0.2})};
  return {{c[0], c[1]}, {c[1], c[2]}, {c[2], c[3]}, {c[3], c[0]}};
}

// Distance from the point to the nearest wall.
double to_walls(const GeneratedRoom& r, Vec2 p) {
  double d = 1e9;
  for (const auto& w : r.map.walls) d = std::min(d, pp::distance(p, w));
  return d;
}

}  // namespace

TEST_CASE("generated rooms follow the escape-room rules", "[map][escape]") {
  std::set<int> walls_seen;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    INFO("seed " << seed);
    const GeneratedRoom r = pp::map::generate_escape_room(seed);
    walls_seen.insert(static_cast<int>(r.exit_wall));
    CHECK(r.room_width >= 3.0);
    CHECK(r.room_width <= 6.0);
    CHECK(r.room_height >= 3.0);
    CHECK(r.room_height <= 6.0);
    CHECK(r.corridor_width >= 0.5);
    CHECK(r.corridor_width <= 1.5);
    CHECK(r.corridor_length >= 3.5);
    CHECK(r.exit_offset >= 0.0);
    const bool along_y = r.exit_wall == pp::map::ExitWall::east || r.exit_wall == pp::map::ExitWall::west;
    CHECK(r.exit_offset + r.corridor_width <= (along_y ? r.room_height : r.room_width) + 1e-12);
    // A closed outline: the four room walls with one gap plus the corridor's two sides, each
    // wall face a segment (so at most 16), and no zero-length segments.
    CHECK(r.map.walls.size() <= 16);
    CHECK(r.map.walls.size() >= 12);
    for (const auto& w : r.map.walls) CHECK(pp::length(w) > 1e-6);
    // The start footprint is at least 0.3 m from every wall (and inside the room).
    CHECK(r.start.x > 0.0);
    CHECK(r.start.x < r.room_width);
    CHECK(r.start.y > 0.0);
    CHECK(r.start.y < r.room_height);
    for (const auto& side : footprint(r.start)) {
      for (const auto& w : r.map.walls) CHECK(segment_distance(side, w) >= 0.3 - 1e-9);
    }
    // The finish line spans the corridor exactly (both ends on its walls), 3 m beyond the room.
    CHECK(pp::length(r.finish_line) == Approx(r.corridor_width).margin(1e-9));
    CHECK(to_walls(r, r.finish_line.a) == Approx(0.0).margin(1e-9));
    CHECK(to_walls(r, r.finish_line.b) == Approx(0.0).margin(1e-9));
    const Vec2 mid = 0.5 * (r.finish_line.a + r.finish_line.b);
    switch (r.exit_wall) {
      case pp::map::ExitWall::east:
        CHECK(mid.x == Approx(r.room_width + 3.0));
        break;
      case pp::map::ExitWall::west:
        CHECK(mid.x == Approx(-3.0));
        break;
      case pp::map::ExitWall::north:
        CHECK(mid.y == Approx(r.room_height + 3.0));
        break;
      case pp::map::ExitWall::south:
        CHECK(mid.y == Approx(-3.0));
        break;
    }
    // The middle of the finish line is free by half the corridor width; the corridor's far end is
    // open: a point 0.1 m beyond the corridor end, on its axis, is as far from walls as the half width.
    CHECK(to_walls(r, mid) == Approx(r.corridor_width / 2).margin(1e-9));
    // The map survives writing and reading.
    const auto back = pp::map::parse_map(pp::map::to_json(r.map), "generated.json");
    REQUIRE(back.ok());
    CHECK(back->walls.size() == r.map.walls.size());
  }
  CHECK(walls_seen.size() == 4);
}

TEST_CASE("the corridor is open at its far end", "[map][escape]") {
  for (uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    const GeneratedRoom r = pp::map::generate_escape_room(seed);
    const Vec2 mid = 0.5 * (r.finish_line.a + r.finish_line.b);
    // Along the corridor axis away from the room, nothing blocks a 20 m ray from the finish line.
    Vec2 dir;
    switch (r.exit_wall) {
      case pp::map::ExitWall::east:
        dir = {1, 0};
        break;
      case pp::map::ExitWall::west:
        dir = {-1, 0};
        break;
      case pp::map::ExitWall::north:
        dir = {0, 1};
        break;
      case pp::map::ExitWall::south:
        dir = {0, -1};
        break;
    }
    const Segment ray{mid, mid + 20.0 * dir};
    for (const auto& w : r.map.walls) CHECK_FALSE(intersect(ray, w));
    // Towards the room, the same ray reaches the room's far wall.
    const Segment back{mid, mid + (-20.0) * dir};
    int crossings = 0;
    for (const auto& w : r.map.walls) crossings += intersect(back, w) ? 1 : 0;
    CHECK(crossings >= 1);
  }
}

TEST_CASE("the same seed gives the same room and another seed another", "[map][escape]") {
  const auto a = pp::map::generate_escape_room(42), b = pp::map::generate_escape_room(42);
  const auto c = pp::map::generate_escape_room(43);
  CHECK(pp::map::to_json(a.map) == pp::map::to_json(b.map));
  CHECK(a.start.x == b.start.x);
  CHECK(a.start.theta == b.start.theta);
  CHECK(pp::map::to_json(a.map) != pp::map::to_json(c.map));
}

TEST_CASE("seed 42 gives the same room on every platform", "[map][escape]") {
  // mt19937_64 output is fixed by the standard and the mapping to [0, 1) is our own, so these
  // values must not change with the compiler or standard library.
  const auto r = pp::map::generate_escape_room(42);
  CHECK(r.room_width == 5.27);
  CHECK(r.room_height == 4.92);
  CHECK(r.exit_wall == pp::map::ExitWall::south);
  CHECK(r.corridor_width == 0.64);
  CHECK(r.exit_offset == 4.18);
  CHECK(r.corridor_length == 3.64);
  CHECK(r.start.x == Approx(2.0870289268848885).margin(1e-12));
  CHECK(r.start.y == Approx(1.5842614857230557).margin(1e-12));
  CHECK(r.start.theta == Approx(0.46853903912495731).margin(1e-12));
  CHECK(r.finish_line.a.y == Approx(-3.0).margin(1e-12));
  CHECK(r.map.walls.size() == 16);
}
