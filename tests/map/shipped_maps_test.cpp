// The maps shipped in maps/ load and are usable: the hospital has the 2020 cabinets, every visit
// target is reachable from the start area with room to spare, and closing a door can be routed round.
#include <catch2/catch.hpp>
#include <cmath>
#include <deque>
#include <string>

#include "core/robot.hpp"
#include "map/map.hpp"

using pp::Segment;
using pp::Vec2;

namespace {

const std::string kMaps = std::string(PICOPILOT_SOURCE_DIR) + "/maps/";

// Free-space grid for a disc robot of `radius`: a cell is free when its centre is at least radius
// from every solid segment.
struct Grid {
  double res = 0.05, ox = 0, oy = 0;
  int cols = 0, rows = 0;
  std::vector<char> free;
  int id(Vec2 p) const {
    const int c = static_cast<int>(std::floor((p.x - ox) / res)), r = static_cast<int>(std::floor((p.y - oy) / res));
    return (c < 0 || r < 0 || c >= cols || r >= rows) ? -1 : r * cols + c;
  }
};

Grid free_grid(const pp::map::Map& m, const std::vector<Segment>& solid, double radius) {
  Grid g;
  g.ox = m.bounds.min_x;
  g.oy = m.bounds.min_y;
  g.cols = static_cast<int>((m.bounds.max_x - m.bounds.min_x) / g.res) + 1;
  g.rows = static_cast<int>((m.bounds.max_y - m.bounds.min_y) / g.res) + 1;
  g.free.assign(static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows), 0);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Vec2 p{g.ox + (c + 0.5) * g.res, g.oy + (r + 0.5) * g.res};
      bool ok = true;
      for (const auto& s : solid) {
        if (pp::distance(p, s) < radius) {
          ok = false;
          break;
        }
      }
      g.free[static_cast<std::size_t>(r) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(c)] = ok;
    }
  }
  return g;
}

std::vector<char> reachable_from(const Grid& g, Vec2 start) {
  std::vector<char> seen(g.free.size(), 0);
  const int s = g.id(start);
  REQUIRE(s >= 0);
  REQUIRE(g.free[static_cast<std::size_t>(s)]);
  std::deque<int> q{s};
  seen[static_cast<std::size_t>(s)] = 1;
  while (!q.empty()) {
    const int i = q.front();
    q.pop_front();
    const int r = i / g.cols, c = i % g.cols;
    const int next[4][2] = {{r + 1, c}, {r - 1, c}, {r, c + 1}, {r, c - 1}};
    for (const auto& n : next) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= g.rows || n[1] >= g.cols) continue;
      const auto j = static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(g.cols) + static_cast<std::size_t>(n[1]);
      if (g.free[j] && !seen[j]) {
        seen[j] = 1;
        q.push_back(static_cast<int>(j));
      }
    }
  }
  return seen;
}

bool intersect(const Segment& p, const Segment& q) {
  const double d1 = pp::cross(p.b - p.a, q.a - p.a), d2 = pp::cross(p.b - p.a, q.b - p.a);
  const double d3 = pp::cross(q.b - q.a, p.a - q.a), d4 = pp::cross(q.b - q.a, p.b - q.a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Clearance between the robot's footprint at pose and a segment.
double footprint_clearance(const pp::Pose2& pose, const Segment& s) {
  using namespace pp::robot;
  const Vec2 c[4] = {
      pp::transform(pose, {kFootprintXMax, kFootprintYMax}), pp::transform(pose, {kFootprintXMin, kFootprintYMax}),
      pp::transform(pose, {kFootprintXMin, kFootprintYMin}), pp::transform(pose, {kFootprintXMax, kFootprintYMin})};
  double d = 1e9;
  for (int k = 0; k < 4; ++k) {
    const Segment side{c[k], c[(k + 1) % 4]};
    if (intersect(side, s)) return 0.0;
    d = std::min(
        {d, pp::distance(side.a, s), pp::distance(side.b, s), pp::distance(s.a, side), pp::distance(s.b, side)});
  }
  return d;
}

Vec2 start_centre(const pp::map::Map& m) {
  Vec2 c;
  const auto pts = pp::map::corners(*m.start_area);
  for (const auto& p : pts) c = c + p;
  return (1.0 / static_cast<double>(pts.size())) * c;
}

// Where the robot drives to before its last short move onto the target: 0.4 m from the front.
Vec2 approach(const pp::map::Cabinet& c) { return pp::position(c.target) + 0.2 * c.outward; }

// A disc of the footprint's half diagonal plus 0.15 m: corridors leave 0.3 m beyond the footprint.
constexpr double kPassRadius = pp::robot::kHalfDiagonal + 0.15;

}  // namespace

TEST_CASE("every shipped map loads", "[map][maps]") {
  for (const char* name : {"hospital.json", "escape_room_1.json", "escape_room_2.json", "open_room.json"}) {
    INFO(name);
    const auto m = pp::map::load_map(kMaps + name);
    INFO((m.ok() ? "" : m.error()));
    CHECK(m.ok());
  }
}

TEST_CASE("hospital: the 2020 cabinets, doors and start area", "[map][maps]") {
  const auto m = pp::map::load_map(kMaps + "hospital.json");
  REQUIRE(m.ok());
  // x range, y range of each cabinet.
  const double expected[7][4] = {{6.1, 6.5, -3.2, -2.8}, {1.9, 2.3, -2.8, -2.4}, {0.2, 0.6, -0.8, -0.4},
                                 {0.2, 0.6, 0.2, 0.6},   {1.9, 2.3, 2.2, 2.6},   {0.2, 0.6, 5.8, 6.2},
                                 {6.1, 6.5, 2.6, 3.0}};
  REQUIRE(m->cabinets.size() == 7);
  for (int i = 0; i < 7; ++i) {
    INFO("cabinet " << i);
    const auto& c = m->cabinets[static_cast<std::size_t>(i)];
    const auto pts = pp::map::corners(c.shape);
    REQUIRE(pts.size() == 4);
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const auto& p : pts) {
      x0 = std::min(x0, p.x);
      x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y);
      y1 = std::max(y1, p.y);
    }
    CHECK(x0 == Approx(expected[i][0]));
    CHECK(x1 == Approx(expected[i][1]));
    CHECK(y0 == Approx(expected[i][2]));
    CHECK(y1 == Approx(expected[i][3]));
    CHECK(c.front_length == Approx(0.4));
    // Its back is against a wall: the centre of the back side lies on a wall segment.
    const Vec2 back = 0.5 * (c.shape.sides[2].a + c.shape.sides[2].b);
    double d = 1e9;
    for (const auto& w : m->walls) d = std::min(d, pp::distance(back, w));
    CHECK(d == Approx(0.0).margin(1e-9));
  }
  REQUIRE(m->doors.size() == 10);
  for (const auto& door : m->doors) {
    const Segment a = door.sides[0], b = door.sides[1];
    const double w = std::max(pp::length(a), pp::length(b));
    CHECK(w >= 0.5);
    CHECK(w <= 1.0);
  }
  REQUIRE(m->start_area.has_value());
  CHECK(std::abs(pp::map::signed_area(*m->start_area)) == Approx(1.0));
}

TEST_CASE("hospital: each visit target is reachable and the robot fits on it", "[map][maps]") {
  const auto m = pp::map::load_map(kMaps + "hospital.json");
  REQUIRE(m.ok());
  const auto solid = pp::map::static_segments(*m);
  const Grid g = free_grid(*m, solid, kPassRadius);
  const auto seen = reachable_from(g, start_centre(*m));
  for (const auto& c : m->cabinets) {
    INFO("cabinet " << c.index);
    const int id = g.id(approach(c));
    REQUIRE(id >= 0);
    CHECK(seen[static_cast<std::size_t>(id)]);
    CHECK(pp::map::in_visit_square(c, pp::position(c.target)));
    // At the target, facing the cabinet: 0.1 m from its front, 0.3 m or more from anything else.
    for (const auto& other : m->cabinets) {
      for (const auto& s : other.shape.sides) {
        const double d = footprint_clearance(c.target, s);
        CHECK(d >= (other.index == c.index ? 0.1 - 1e-9 : 0.3 - 1e-9));
      }
    }
    for (const auto& w : m->walls) CHECK(footprint_clearance(c.target, w) >= 0.3 - 1e-9);
  }
}

TEST_CASE("hospital: any start pose in the start area is collision free", "[map][maps]") {
  const auto m = pp::map::load_map(kMaps + "hospital.json");
  REQUIRE(m.ok());
  for (const auto& corner : pp::map::corners(*m->start_area)) {
    for (const auto& s : pp::map::static_segments(*m)) {
      CHECK(pp::distance(corner, s) >= pp::robot::kHalfDiagonal + 0.02);
    }
  }
}

TEST_CASE("hospital: one closed door can be routed round", "[map][maps]") {
  const auto m = pp::map::load_map(kMaps + "hospital.json");
  REQUIRE(m.ok());
  // Door 1 (L2 - hallway) closed: cabinets 2 and 3 through L1. Door 0 (L1 - hallway) closed:
  // cabinet 1 through L2. Door 5 (R1 - hallway) closed: cabinet 0 through R2. Door 6 closed:
  // cabinet 6 through the north doorway (door 8).
  const std::pair<int, std::vector<int>> cases[] = {{1, {2, 3}}, {0, {1}}, {5, {0}}, {6, {6}}, {8, {6}}};
  for (const auto& [door, cabinets] : cases) {
    INFO("door " << door << " closed");
    auto solid = pp::map::static_segments(*m);
    const auto d = pp::map::door_segments(*m, door);
    solid.insert(solid.end(), d.begin(), d.end());
    const Grid g = free_grid(*m, solid, kPassRadius);
    const auto seen = reachable_from(g, start_centre(*m));
    for (int c : cabinets) {
      INFO("cabinet " << c);
      CHECK(seen[static_cast<std::size_t>(g.id(approach(m->cabinets[static_cast<std::size_t>(c)])))]);
    }
  }
  // With doors 0 and 1 both closed, the west rooms L1 and L2 are cut off.
  auto solid = pp::map::static_segments(*m);
  for (int door : {0, 1}) {
    const auto d = pp::map::door_segments(*m, door);
    solid.insert(solid.end(), d.begin(), d.end());
  }
  const Grid g = free_grid(*m, solid, kPassRadius);
  const auto seen = reachable_from(g, start_centre(*m));
  for (int c : {1, 2, 3})
    CHECK_FALSE(seen[static_cast<std::size_t>(g.id(approach(m->cabinets[static_cast<std::size_t>(c)])))]);
  CHECK(seen[static_cast<std::size_t>(g.id(approach(m->cabinets[4])))]);
}
