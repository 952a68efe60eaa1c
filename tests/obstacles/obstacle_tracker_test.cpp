// ObstacleTracker on synthetic scans ray-cast in a two-room map with a door and a cabinet:
// walls make no obstacles, a static box stays static, a moving actor is tracked with its velocity
// and classified dynamic, a closed door is recognised.
#include "obstacles/obstacle_tracker.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "sensing/scan_interpreter.hpp"
#include "synthetic_scan.hpp"

using namespace pp;
using namespace pp::obstacles;

namespace {

// Room A [0, 6] x [0, 4] with a 1 m doorway in its wall x = 6 (y in [1.5, 2.5]) to room B
// [6, 9] x [0, 4]; a 0.6 x 0.6 cabinet in room A's top-left corner; the door is a 0.1 m thick
// rectangle across the doorway.
map::Polygon rectangle(Vec2 lo, Vec2 hi) {
  const Vec2 a = lo, b{hi.x, lo.y}, c = hi, d{lo.x, hi.y};
  return {{{a, b}, {b, c}, {c, d}, {d, a}}};
}

map::Map two_rooms() {
  map::Map m;
  m.source = "two_rooms (test)";
  m.walls = {{{0, 0}, {9, 0}}, {{9, 0}, {9, 4}},   {{9, 4}, {0, 4}},
             {{0, 4}, {0, 0}}, {{6, 0}, {6, 1.5}}, {{6, 2.5}, {6, 4}}};
  map::Cabinet cab;
  cab.index = 0;
  cab.shape = rectangle({0.0, 3.4}, {0.6, 4.0});
  m.cabinets.push_back(cab);
  m.doors.push_back(rectangle({5.95, 1.5}, {6.05, 2.5}));
  m.bounds = {0, 0, 9, 4};
  return m;
}

// What the laser sees: the map's walls and cabinets, the door if closed, and extra objects.
std::vector<Segment> world_of(const map::Map& m, bool door_closed, const std::vector<Segment>& extra = {}) {
  std::vector<Segment> w = m.walls;
  for (const auto& c : m.cabinets) test::append(w, c.shape.sides);
  if (door_closed) test::append(w, m.doors[0].sides);
  test::append(w, extra);
  return w;
}

// Runs the sensing step and the tracker on one ray-cast scan.
struct Harness {
  explicit Harness(const map::Map& m, const TrackerParams& p = {}) : tracker(std::make_unique<ObstacleTracker>(m, p)) {}

  const msgs::Obstacles& step(const std::vector<Segment>& world, const Pose2& robot, double t_s) {
    const int64_t t_ns = static_cast<int64_t>(std::llround(t_s * 1e9));
    const auto scan = std::make_unique<msgs::LaserScan>(test::make_scan(world, robot, 0.01, noise, t_ns));
    interp.interpret(*scan, *points);
    tracker->update(t_ns, *points, robot, *out);
    return *out;
  }

  std::unique_ptr<ObstacleTracker> tracker;
  sensing::ScanInterpreter interp;
  test::Noise noise{42};
  std::unique_ptr<sensing::ScanPoints> points = std::make_unique<sensing::ScanPoints>();
  std::unique_ptr<msgs::Obstacles> out = std::make_unique<msgs::Obstacles>();
};

constexpr double kDt = 1.0 / 30.0;

}  // namespace

TEST_CASE("walls, the cabinet and the door make no obstacles", "[tracker]") {
  const map::Map m = two_rooms();
  for (const bool closed : {false, true}) {
    Harness h(m);
    const std::vector<Segment> world = world_of(m, closed);
    for (int i = 0; i < 60; ++i) {
      // Turning in place, so every wall, the cabinet and the doorway pass through the view.
      const Pose2 robot{2.0, 2.0, 0.1 * i};
      const msgs::Obstacles& out = h.step(world, robot, i * kDt);
      REQUIRE(out.count == 0);
      REQUIRE(h.tracker->stats().clusters == 0);
      REQUIRE(h.tracker->stats().explained == h.tracker->stats().points);
    }
    // A localization error of 4 cm and 1 degree is still explained by the 10 cm tolerance.
    const msgs::Obstacles& out = h.step(world, {2.04, 1.97, 0.0}, 3.0);
    CHECK(out.count == 0);
    CHECK(out.header.seq == 61);
    CHECK(out.header.stamp_ns == 3000000000);
  }
}

TEST_CASE("a static box is one static obstacle with about zero velocity", "[tracker]") {
  const map::Map m = two_rooms();
  const Vec2 box_centre{4.0, 1.0};
  const std::vector<Segment> world = world_of(m, false, test::box(box_centre, 0.4, 0.4));
  Harness h(m);
  // The robot drives past the box at 0.3 m/s, so the faces in view change (two faces, the front
  // face only, two faces again).
  uint32_t id = 0;
  for (int i = 0; i <= 200; ++i) {
    const double t = i * kDt;
    const Pose2 robot{2.0, 0.5 + 0.3 * t, 0.0};
    const msgs::Obstacles& out = h.step(world, robot, t);
    if (i < 1) continue;  // published from the second measurement
    REQUIRE(out.count == 1);
    const msgs::Obstacle& o = out.items[0];
    if (id == 0) id = o.id;
    REQUIRE(o.id == id);  // one track all along
    REQUIRE_FALSE(o.dynamic);
    // While the far ends of the faces come into view the size grows and the centre moves a little:
    // the velocity estimate settles within half a second.
    if (t < 0.5) continue;
    REQUIRE(std::hypot(o.vx, o.vy) < 0.03);
    REQUIRE(std::fabs(o.x - box_centre.x) < 0.02);
    REQUIRE(std::fabs(o.y - box_centre.y) < 0.02);
  }
  const msgs::Obstacle& o = h.out->items[0];
  CHECK(o.length == Approx(0.4).margin(0.02));
  CHECK(o.width == Approx(0.4).margin(0.02));
  // Robot at (2, 2.5): nearest box point (3.8, 1.2).
  CHECK(o.distance == Approx(std::hypot(1.8, 1.3)).margin(0.03));
}

TEST_CASE("a moving actor is tracked with its velocity and classified dynamic", "[tracker]") {
  const map::Map m = two_rooms();
  struct Motion {
    Vec2 start;
    Vec2 velocity;
  };
  // Across the robot's view (the visible faces change as it passes the x axis) and diagonally.
  for (const Motion mo : {Motion{{3.5, 0.6}, {0.0, 0.5}}, Motion{{2.5, 3.2}, {0.4, -0.3}}}) {
    Harness h(m);
    const Pose2 robot{1.2, 2.0, 0.0};
    bool seen_dynamic = false;
    double worst_speed_error = 0.0, worst_position_error = 0.0;
    const int steps = 150;  // 5 s: the actor travels 2.5 m
    for (int i = 0; i <= steps; ++i) {
      const double t = i * kDt;
      const Vec2 actor = mo.start + t * mo.velocity;
      const msgs::Obstacles& out = h.step(world_of(m, false, test::box(actor, 0.3, 0.3)), robot, t);
      if (t < 1.0) continue;  // the velocity estimate settles first
      REQUIRE(out.count == 1);
      const msgs::Obstacle& o = out.items[0];
      worst_speed_error = std::fmax(worst_speed_error, norm(Vec2{o.vx, o.vy} - mo.velocity));
      worst_position_error = std::fmax(worst_position_error, norm(Vec2{o.x, o.y} - actor));
      REQUIRE(o.dynamic);
      seen_dynamic = true;
      REQUIRE(o.length == Approx(0.3).margin(0.03));
      REQUIRE(o.width == Approx(0.3).margin(0.03));
    }
    CHECK(seen_dynamic);
    CHECK(worst_speed_error < 0.1);
    CHECK(worst_position_error < 0.05);
    INFO("worst speed error " << worst_speed_error << " position " << worst_position_error);
  }
}

TEST_CASE("a box and an actor side by side: one static, one dynamic", "[tracker]") {
  const map::Map m = two_rooms();
  Harness h(m);
  const Pose2 robot{1.0, 2.0, 0.0};
  const Vec2 box_centre{3.0, 3.0};
  for (int i = 0; i <= 90; ++i) {
    const double t = i * kDt;
    const Vec2 actor{4.0, 0.8 + 0.5 * t};
    std::vector<Segment> extra = test::box(box_centre, 0.4, 0.4);
    test::append(extra, test::box(actor, 0.3, 0.3));
    h.step(world_of(m, false, extra), robot, t);
  }
  const msgs::Obstacles& out = *h.out;
  REQUIRE(out.count == 2);
  const int box_index = std::fabs(out.items[0].x - box_centre.x) < 0.1 ? 0 : 1;
  const msgs::Obstacle& box = out.items[box_index];
  const msgs::Obstacle& actor = out.items[1 - box_index];
  CHECK_FALSE(box.dynamic);
  CHECK(std::hypot(box.vx, box.vy) < 0.05);
  CHECK(actor.dynamic);
  CHECK(actor.vy == Approx(0.5).margin(0.1));
  CHECK(actor.x == Approx(4.0).margin(0.05));
  CHECK(box.id != actor.id);
}

TEST_CASE("a dynamic track turns static only after it has been slow for a while", "[tracker]") {
  const map::Map m = two_rooms();
  Harness h(m);  // static below 0.1 m/s for 1 s
  const Pose2 robot{1.0, 2.0, 0.0};
  Vec2 actor{3.5, 1.0};
  int i = 0;
  for (; i <= 60; ++i) {  // 2 s at 0.5 m/s
    actor = Vec2{3.5, 1.0 + 0.5 * i * kDt};
    h.step(world_of(m, false, test::box(actor, 0.3, 0.3)), robot, i * kDt);
  }
  REQUIRE(h.out->count == 1);
  REQUIRE(h.out->items[0].dynamic);
  // It stops. Half a second later it is still dynamic (hysteresis), after 2 s it is static.
  const int stop = i;
  for (; i <= stop + 15; ++i) h.step(world_of(m, false, test::box(actor, 0.3, 0.3)), robot, i * kDt);
  CHECK(h.out->items[0].dynamic);
  for (; i <= stop + 60; ++i) h.step(world_of(m, false, test::box(actor, 0.3, 0.3)), robot, i * kDt);
  REQUIRE(h.out->count == 1);
  CHECK_FALSE(h.out->items[0].dynamic);
  CHECK(std::hypot(h.out->items[0].vx, h.out->items[0].vy) < 0.1);
}

TEST_CASE("a closed door is recognised, an open one too, and points on it are no obstacle", "[doors]") {
  const map::Map m = two_rooms();
  Harness h(m);
  const Pose2 robot{3.0, 2.0, 0.0};  // facing the doorway 3 m ahead
  CHECK(h.tracker->door_count() == 1);
  CHECK(h.tracker->door_state(0) == DoorState::kUnknown);
  CHECK_FALSE(h.tracker->door_closed(0));

  h.step(world_of(m, false), robot, 0.0);
  CHECK(h.tracker->door_state(0) == DoorState::kOpen);
  CHECK_FALSE(h.tracker->door_closed(0));

  const msgs::Obstacles& out = h.step(world_of(m, true), robot, kDt);
  CHECK(h.tracker->door_closed(0));
  CHECK(h.tracker->door_state(0) == DoorState::kClosed);
  CHECK(out.count == 0);
  CHECK(h.tracker->stats().clusters == 0);

  // Turned away (the doorway out of view): the last state stays.
  h.step(world_of(m, true), {3.0, 2.0, kPi}, 2 * kDt);
  CHECK(h.tracker->door_closed(0));
  // Opened again.
  h.step(world_of(m, false), robot, 3 * kDt);
  CHECK(h.tracker->door_state(0) == DoorState::kOpen);
  CHECK_FALSE(h.tracker->door_closed(1));  // no such door
  CHECK_FALSE(h.tracker->door_closed(-1));
}

TEST_CASE("a person standing in the open doorway closes the door, beyond it is an obstacle", "[doors]") {
  // The limit of recognising doors by occupancy: documented behaviour, not a wish.
  const map::Map m = two_rooms();
  Harness h(m);
  const Pose2 robot{3.0, 2.0, 0.0};
  h.step(world_of(m, false, test::box({6.0, 2.0}, 0.1, 0.3)), robot, 0.0);
  CHECK(h.tracker->door_closed(0));
  // A box in room B, seen through the open doorway, is an obstacle and the door is open.
  Harness g(m);
  for (int i = 0; i < 3; ++i) g.step(world_of(m, false, test::box({7.5, 2.0}, 0.3, 0.3)), robot, i * kDt);
  CHECK(g.tracker->door_state(0) == DoorState::kOpen);
  REQUIRE(g.out->count == 1);
  // Seen face-on only its front face (x = 7.35) is known; its depth is not.
  CHECK(g.out->items[0].x == Approx(7.35).margin(0.02));
  CHECK(g.out->items[0].y == Approx(2.0).margin(0.02));
}

TEST_CASE("tracks unseen for longer than drop_after_s are dropped", "[tracker]") {
  const map::Map m = two_rooms();
  Harness h(m);  // drop after 1 s
  const Pose2 robot{2.0, 2.0, 0.0};
  int i = 0;
  for (; i < 10; ++i) h.step(world_of(m, false, test::box({4.0, 2.0}, 0.4, 0.4)), robot, i * kDt);
  REQUIRE(h.out->count == 1);
  const double gone = i * kDt;
  for (; i * kDt - gone < 0.95; ++i) h.step(world_of(m, false), robot, i * kDt);
  CHECK(h.out->count == 1);  // remembered while unseen
  for (; i * kDt - gone < 1.1; ++i) h.step(world_of(m, false), robot, i * kDt);
  CHECK(h.out->count == 0);
  CHECK(h.tracker->stats().tracks == 0);
}

TEST_CASE("a new track is published from its second measurement", "[tracker]") {
  const map::Map m = two_rooms();
  Harness h(m);
  const std::vector<Segment> world = world_of(m, false, test::box({4.0, 2.0}, 0.4, 0.4));
  h.step(world, {2.0, 2.0, 0.0}, 0.0);
  CHECK(h.out->count == 0);
  CHECK(h.tracker->stats().tracks == 1);
  CHECK(h.tracker->stats().new_tracks == 1);
  h.step(world, {2.0, 2.0, 0.0}, kDt);
  REQUIRE(h.out->count == 1);
  CHECK(h.tracker->stats().associated == 1);
  // Seen face-on: only the front face (x = 3.8) is in view, the depth is not yet known.
  CHECK(h.out->items[0].x == Approx(3.8).margin(0.02));
  CHECK(h.out->items[0].y == Approx(2.0).margin(0.02));
  CHECK(h.out->items[0].width == Approx(0.4).margin(0.03));
  CHECK(h.out->items[0].distance == Approx(1.8).margin(0.02));
}

TEST_CASE("a person who walked past out of the laser's view is kept, predicted, for blind_keep_s", "[tracker]") {
  // The robot faces +x; a person walks -x at 0.5 m/s 0.8 m to its left and passes beyond the
  // beams' +-2 rad (behind-left of the robot), where the laser cannot see it.
  const map::Map m = two_rooms();
  Harness h(m);  // drop after 1 s, kept 3 s out of view
  const Pose2 robot{3.0, 2.0, 0.0};
  const Vec2 v{-0.5, 0.0};
  double last_seen = -1.0;
  Vec2 last_position;
  int i = 0;
  for (; i * kDt < 8.0; ++i) {
    const double t = i * kDt;
    const Vec2 person = Vec2{5.5, 2.8} + t * v;
    const msgs::Obstacles& out = h.step(world_of(m, false, test::box(person, 0.3, 0.3)), robot, t);
    if (h.tracker->stats().associated > 0) {
      last_seen = t;
      last_position = person;
    }
    if (last_seen < 0.0 || t - last_seen < 0.2) continue;
    const double unseen = t - last_seen;
    INFO("unseen for " << unseen << " s, last seen at x " << last_position.x);
    if (unseen <= 2.9) {
      // Out of view: still there, dynamic, moving on along its way at its last velocity. (Across
      // its way the estimate drifts: as the object left the view its visible part shrank.)
      REQUIRE(out.count == 1);
      CHECK(out.items[0].dynamic);
      CHECK(out.items[0].vx == Approx(v.x).margin(0.1));
      CHECK(out.items[0].x == Approx(last_position.x + unseen * v.x).margin(0.3));
    } else if (unseen >= 3.1) {
      CHECK(out.count == 0);
    }
  }
  REQUIRE(last_seen > 0.0);
  // It left the view on the robot's left, beyond the +-2 rad beams (centre x < 3 + 0.8 / tan(2.0) = 2.63).
  CHECK(last_position.x < 2.8);
  CHECK(last_position.x > 2.2);
}

TEST_CASE("a person walking through the open doorway does not close the door and stays one track", "[doors]") {
  const map::Map m = two_rooms();
  Harness h(m);
  const Pose2 robot{3.0, 1.2, 0.0};  // below the doorway's axis: it sees the person from the side
  bool ever_closed = false;
  int tracked_in_doorway = 0, doorway_steps = 0;
  for (int i = 0; i * kDt < 6.0; ++i) {
    const double t = i * kDt;
    const Vec2 person{4.5 + 0.5 * t, 2.0};
    const msgs::Obstacles& out = h.step(world_of(m, false, test::box(person, 0.3, 0.3)), robot, t);
    ever_closed = ever_closed || h.tracker->door_closed(0);
    if (std::fabs(person.x - 6.0) < 0.15) {
      ++doorway_steps;
      if (out.count == 1 && out.items[0].dynamic) ++tracked_in_doorway;
    }
  }
  CHECK_FALSE(ever_closed);
  REQUIRE(doorway_steps > 5);
  CHECK(tracked_in_doorway == doorway_steps);
}

TEST_CASE("a box leaving the laser's view as the robot turns stays static and is not kept behind", "[tracker]") {
  // The robot turns in place; a box 1.4 m away passes out of the view across the -2 rad beam. Its
  // visible part shrinks there, and a centre measured from that part moves with it: the track is
  // only predicted while the edge of the view cuts it.
  const map::Map m = two_rooms();
  Harness h(m);
  const Vec2 box_at{4.0, 1.0};
  const std::vector<Segment> world = world_of(m, false, test::box(box_at, 0.4, 0.3));
  double fastest = 0.0, last_seen = -1.0;
  int cut = 0;
  for (int i = 0; i * kDt < 5.0; ++i) {
    const double t = i * kDt;
    const Pose2 robot{3.0, 2.0, 0.6 * std::min(t, 3.5)};  // turning counter-clockwise, then still
    const msgs::Obstacles& out = h.step(world, robot, t);
    cut += static_cast<int>(h.tracker->stats().cut);
    if (h.tracker->stats().associated > 0) last_seen = t;
    for (uint32_t k = 0; k < out.count; ++k) {
      INFO("t " << t << " s: track at (" << out.items[k].x << ", " << out.items[k].y << "), v (" << out.items[k].vx
                << ", " << out.items[k].vy << ")");
      CHECK_FALSE(out.items[k].dynamic);
      fastest = std::max(fastest, std::hypot(out.items[k].vx, out.items[k].vy));
      CHECK(norm(Vec2{out.items[k].x, out.items[k].y} - box_at) < 0.1);
    }
  }
  CHECK(cut > 0);        // the view's edge did cut it
  CHECK(fastest < 0.1);  // static: it never seemed to move
  REQUIRE(last_seen > 0.0);
  REQUIRE(last_seen < 3.5);  // out of view at the end ...
  CHECK(h.out->count == 0);  // ... and not kept there: only dynamic tracks are
}
