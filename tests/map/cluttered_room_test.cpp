// Cluttered escape rooms (issue 18) keep to their description for many seeds: room 3.5-6 m, an
// alcove 0.7 x 0.45 m, two 0.4 m boxes clear of walls, exit and alcove, a corridor 0.6-1.2 m wide
// bending once, the finish line across its second leg, a start clear of everything, the same room
// for the same seed.
#include "map/cluttered_room.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

using pp::Segment;
using pp::Vec2;
using pp::map::ClutteredRoom;

namespace {

double to_walls(const ClutteredRoom& r, Vec2 p) {
  double d = 1e9;
  for (const auto& w : r.map.walls) d = std::min(d, pp::distance(p, w));
  return d;
}

}  // namespace

TEST_CASE("cluttered rooms follow their description", "[map][escape]") {
  int left = 0;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    INFO("seed " << seed);
    const ClutteredRoom r = pp::map::generate_cluttered_room(seed);
    CHECK(r.room_width >= 3.5);
    CHECK(r.room_width <= 6.0);
    CHECK(r.room_height >= 3.5);
    CHECK(r.room_height <= 6.0);
    CHECK(r.corridor_width >= 0.6);
    CHECK(r.corridor_width <= 1.2);
    CHECK(r.first_leg >= 1.5);
    CHECK(r.first_leg <= 2.5);
    CHECK(r.second_leg >= 2.0);
    CHECK(r.second_leg <= 3.0);
    left += r.turns_left ? 1 : 0;
    // One closed outline (room 4 + alcove 4 + corridor 2 x 3 inner faces, the same outside, two
    // end caps, fewer where the exit is flush with a corner), no zero-length wall.
    CHECK(r.map.walls.size() >= 24);
    CHECK(r.map.walls.size() <= 28);
    for (const auto& w : r.map.walls) CHECK(pp::length(w) > 1e-6);
    // The finish line spans the corridor's second leg, second_leg beyond the bend.
    CHECK(pp::length(r.finish_line) == Approx(r.corridor_width).margin(1e-9));
    CHECK(to_walls(r, r.finish_line.a) == Approx(0.0).margin(1e-9));
    CHECK(to_walls(r, r.finish_line.b) == Approx(0.0).margin(1e-9));
    const Vec2 mid = 0.5 * (r.finish_line.a + r.finish_line.b);
    CHECK(pp::norm(mid - r.bend) == Approx(r.second_leg).margin(1e-9));
    CHECK(to_walls(r, mid) == Approx(r.corridor_width / 2).margin(1e-9));
    // The alcove: the middle of its opening is 0.35 m from its sides (nearer than its 0.45 m back).
    CHECK(to_walls(r, r.alcove_mid) == Approx(0.5 * pp::map::kAlcoveWidth).margin(1e-9));
    // Two boxes, each at least 0.9 m (centre) from every wall, 1.3 m apart.
    REQUIRE(r.boxes.size() == 2);
    for (const auto& b : r.boxes) CHECK(to_walls(r, pp::position(b)) >= 0.9 - 1e-9);
    CHECK(pp::norm(pp::position(r.boxes[0]) - pp::position(r.boxes[1])) >= 1.3);
    // The start: its centre clear of walls and boxes.
    CHECK(to_walls(r, pp::position(r.start)) >= 0.3 + 0.1);
    for (const auto& b : r.boxes) CHECK(pp::norm(pp::position(b) - pp::position(r.start)) >= 0.3 + 0.224 + 0.28);
    // Within the map format's extent.
    CHECK(std::max({std::fabs(r.map.bounds.min_x), std::fabs(r.map.bounds.max_x), std::fabs(r.map.bounds.min_y),
                    std::fabs(r.map.bounds.max_y)}) < pp::map::kMaxMapCoordinate);
    const auto back = pp::map::parse_map(pp::map::to_json(r.map), "cluttered.json");
    REQUIRE(back.ok());
    CHECK(back->walls.size() == r.map.walls.size());
  }
  CHECK(left > 100);
  CHECK(left < 200);
}

TEST_CASE("cluttered rooms: the same seed gives the same room and another seed another", "[map][escape]") {
  const auto a = pp::map::generate_cluttered_room(7), b = pp::map::generate_cluttered_room(7);
  const auto c = pp::map::generate_cluttered_room(8);
  CHECK(pp::map::to_json(a.map) == pp::map::to_json(b.map));
  CHECK(a.start.theta == b.start.theta);
  CHECK(a.boxes[1].x == b.boxes[1].x);
  CHECK(pp::map::to_json(a.map) != pp::map::to_json(c.map));
}
