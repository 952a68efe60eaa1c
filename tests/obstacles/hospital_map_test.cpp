// ObstacleTracker on the shipped hospital map (maps/hospital.json, loaded by the map module): a drive
// along the hallway sees thick walls, cabinets and doors but reports no obstacles, recognises the
// hallway doors as closed or open, and tracks a person walking towards the robot.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "map/map.hpp"
#include "obstacles/obstacle_tracker.hpp"
#include "sensing/scan_interpreter.hpp"
#include "synthetic_scan.hpp"

using namespace pp;
using namespace pp::obstacles;

namespace {

map::Map hospital() {
  auto m = map::load_map(std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json");
  REQUIRE(m.ok());
  return *m;
}

std::vector<Segment> hospital_world(const map::Map& m, bool doors_closed, const std::vector<Segment>& extra = {}) {
  std::vector<Segment> w = map::static_segments(m);
  if (doors_closed)
    for (int i = 0; i < static_cast<int>(m.doors.size()); ++i) test::append(w, map::door_segments(m, i));
  test::append(w, extra);
  return w;
}

// The doors in the hallway's walls (x = 2.3..2.5 and x = 4.0..4.2).
std::vector<int> hallway_doors(const map::Map& m) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(m.doors.size()); ++i) {
    double lo = 1e9, hi = -1e9;
    for (const Segment& s : m.doors[static_cast<std::size_t>(i)].sides) {
      lo = std::fmin(lo, s.a.x);
      hi = std::fmax(hi, s.a.x);
    }
    if (hi - lo < 0.3 && ((lo > 2.2 && hi < 2.6) || (lo > 3.9 && hi < 4.3))) out.push_back(i);
  }
  return out;
}

constexpr double kDt = 1.0 / 30.0;

}  // namespace

TEST_CASE("driving the hospital hallway: no obstacles, hallway doors closed or open", "[hospital]") {
  const map::Map m = hospital();
  const std::vector<int> doors = hallway_doors(m);
  REQUIRE(doors.size() == 8);
  for (const bool closed : {true, false}) {
    ObstacleTracker tracker(m);
    sensing::ScanInterpreter interp;
    test::Noise noise(5);
    auto pts = std::make_unique<sensing::ScanPoints>();
    auto out = std::make_unique<msgs::Obstacles>();
    const std::vector<Segment> world = hospital_world(m, closed);
    uint32_t max_count = 0;
    for (int i = 0; i * kDt * 0.5 < 8.5; ++i) {
      const double t = i * kDt;
      // Up the hallway's centre line at 0.5 m/s, weaving the heading by +-0.5 rad.
      const Pose2 robot{3.25, -2.5 + 0.5 * t, kPi / 2 + 0.5 * std::sin(t)};
      const int64_t t_ns = static_cast<int64_t>(std::llround(t * 1e9));
      const auto scan = std::make_unique<msgs::LaserScan>(test::make_scan(world, robot, 0.01, noise, t_ns));
      REQUIRE(interp.interpret(*scan, *pts).good);
      tracker.update(t_ns, *pts, robot, *out);
      max_count = std::max(max_count, out->count);
    }
    CHECK(max_count == 0);
    for (const int d : doors) {
      INFO("door " << d << (closed ? " closed" : " open"));
      CHECK(tracker.door_state(d) == (closed ? DoorState::kClosed : DoorState::kOpen));
    }
  }
}

TEST_CASE("a person walking down the hospital hallway towards the robot is dynamic", "[hospital]") {
  const map::Map m = hospital();
  ObstacleTracker tracker(m);
  sensing::ScanInterpreter interp;
  test::Noise noise(6);
  auto pts = std::make_unique<sensing::ScanPoints>();
  auto out = std::make_unique<msgs::Obstacles>();
  const Pose2 robot{3.25, -2.5, kPi / 2};
  const Vec2 velocity{0.0, -0.5};
  for (int i = 0; i <= 120; ++i) {
    const double t = i * kDt;
    const Vec2 person = Vec2{3.0, 5.0} + t * velocity;
    // A person as a 16-sided polygon of radius 0.2.
    std::vector<Segment> disc;
    for (int k = 0; k < 16; ++k) {
      const double a0 = 2.0 * kPi * k / 16, a1 = 2.0 * kPi * (k + 1) / 16;
      disc.push_back(
          {person + 0.2 * Vec2{std::cos(a0), std::sin(a0)}, person + 0.2 * Vec2{std::cos(a1), std::sin(a1)}});
    }
    const int64_t t_ns = static_cast<int64_t>(std::llround(t * 1e9));
    const auto scan =
        std::make_unique<msgs::LaserScan>(test::make_scan(hospital_world(m, false, disc), robot, 0.01, noise, t_ns));
    interp.interpret(*scan, *pts);
    tracker.update(t_ns, *pts, robot, *out);
    if (t < 1.0) continue;
    REQUIRE(out->count == 1);
    const msgs::Obstacle& o = out->items[0];
    REQUIRE(o.dynamic);
    REQUIRE(norm(Vec2{o.vx, o.vy} - velocity) < 0.1);
    // Only the near half of the disc is ever in view, so its depth is seen as 0.2 m, not 0.4 m: the
    // reported centre lies about half a radius towards the robot, the near face is exact.
    REQUIRE(norm(Vec2{o.x, o.y} - person) < 0.13);
    REQUIRE(o.length == Approx(0.4).margin(0.05));  // across: nearly the whole diameter
    REQUIRE(o.width == Approx(0.2).margin(0.03));
    REQUIRE(o.distance == Approx(norm(person - position(robot)) - 0.2).margin(0.03));
  }
}
