// The escape's memory of openings and its look through one: an alcove (0.45 m deep) is never deep
// enough, a corridor is; dead ends stay dead ends when seen again from elsewhere; the next opening
// is a deep one before a near one, and never a dead end.
#include "mission/opening_memory.hpp"

#include <catch2/catch.hpp>

#include "mini_world.hpp"
#include "mission/gap_detector.hpp"
#include "sensing/scan_interpreter.hpp"

using namespace pp;
using namespace pp::mission;
using namespace pp::mission::test;

namespace {

// A 4 x 4 m room with a 0.7 m alcove 0.45 m deep in the west wall (y 2.0-2.7) and a 0.8 m
// corridor 4 m long in the east wall (y 1.0-1.8).
Walls alcove_room() {
  Room r = make_room(4.0, 4.0, Side::east, 1.0, 0.8);
  Walls w;
  for (const Segment& s : r.walls) {
    // Replace the west wall (x = 0) by one with a notch.
    if (std::fabs(s.a.x) < 1e-9 && std::fabs(s.b.x) < 1e-9) continue;
    w.push_back(s);
  }
  w.push_back({{0.0, 0.0}, {0.0, 2.0}});
  w.push_back({{0.0, 2.0}, {-0.45, 2.0}});
  w.push_back({{-0.45, 2.0}, {-0.45, 2.7}});
  w.push_back({{-0.45, 2.7}, {0.0, 2.7}});
  w.push_back({{0.0, 2.7}, {0.0, 4.0}});
  return w;
}

sensing::ScanPoints scan_from(const Walls& walls, const Pose2& pose) {
  sensing::ScanInterpreter interpreter;
  sensing::ScanPoints points;
  interpreter.interpret(cast_scan(walls, pose, 0.005, 3), points);
  return points;
}

Gap gap_at(Vec2 a, Vec2 b, double reach) {
  Gap g;
  g.a = a;
  g.b = b;
  g.mid = 0.5 * (a + b);
  g.width = norm(a - b);
  const Vec2 u = (1.0 / g.width) * (a - b);
  g.direction = {u.y, -u.x};
  g.reach = reach;
  return g;
}

}  // namespace

TEST_CASE("reach_behind: an alcove shows its back wall, a corridor more than a body length") {
  const Walls walls = alcove_room();
  // Facing the alcove from 0.5 m in front of it, and the corridor from 0.5 m in front of it.
  const sensing::ScanPoints at_alcove = scan_from(walls, {0.5, 2.35, kPi});
  const double alcove = reach_behind(at_alcove, transform(inverse(Pose2{0.5, 2.35, kPi}), {0.0, 2.0}),
                                     transform(inverse(Pose2{0.5, 2.35, kPi}), {0.0, 2.7}), 0.1);
  CHECK(alcove == Approx(0.45).margin(0.03));
  const Pose2 at{3.5, 1.4, 0.0};
  const sensing::ScanPoints at_exit = scan_from(walls, at);
  const double exit =
      reach_behind(at_exit, transform(inverse(at), {4.0, 1.0}), transform(inverse(at), {4.0, 1.8}), 0.1);
  CHECK(exit >= 3.0);  // the open end: no return
}

TEST_CASE("gap detector: the alcove is a gap, seen shallow; the corridor is seen deep") {
  const Walls walls = alcove_room();
  GapDetector detector;
  const sensing::ScanPoints points = scan_from(walls, {2.0, 2.0, kPi});  // facing the alcove
  REQUIRE(detector.detect(points) >= 1);
  bool alcove = false;
  for (int i = 0; i < detector.gap_count(); ++i) {
    const Vec2 mid = transform(Pose2{2.0, 2.0, kPi}, detector.gap(i).mid);
    if (norm(mid - Vec2{0.0, 2.35}) < 0.1) {
      alcove = true;
      CHECK(detector.gap(i).width == Approx(0.7).margin(0.05));
      CHECK(detector.gap(i).reach < 0.6);
    }
  }
  CHECK(alcove);
  const sensing::ScanPoints towards_exit = scan_from(walls, {2.0, 1.4, 0.0});
  Gap exit;
  REQUIRE(detector.find_exit(towards_exit, exit));
  CHECK(exit.reach >= 1.0);
}

TEST_CASE("opening memory: candidates, dead ends kept, deep ones first") {
  OpeningMemory memory;
  const Pose2 odom{};
  // An alcove seen twice (shallow), a corridor seen once (deep).
  const Gap alcove = gap_at({-2.0, 0.35}, {-2.0, -0.35}, 0.45);
  CHECK(memory.observe(alcove, odom) == 0);
  CHECK(memory.next({0.0, 0.0}) == -1);  // one sighting is not yet a candidate
  CHECK(memory.observe(alcove, odom) == 0);
  CHECK(memory.next({0.0, 0.0}) == 0);
  CHECK_FALSE(memory.confirmed_deep(0));
  const Gap corridor = gap_at({3.0, -0.4}, {3.0, 0.4}, 2.5);
  CHECK(memory.observe(corridor, odom) == 1);
  CHECK(memory.observe(corridor, odom) == 1);
  CHECK(memory.confirmed_deep(1));
  CHECK(memory.next({-1.5, 0.0}) == 1);  // deep before near
  memory.judge(0, OpeningState::dead_end);
  // Seen again from elsewhere, a little off: still the same dead end, never the next one.
  const Gap again = gap_at({-2.0, 0.55}, {-2.05, -0.2}, 0.5);
  CHECK(memory.observe(again, Pose2{0.1, 0.0, 0.0}) == 0);
  CHECK(memory[0].state == OpeningState::dead_end);
  memory.judge(1, OpeningState::dead_end);
  CHECK(memory.next({0.0, 0.0}) == -1);
  CHECK(memory.count() == 2);
}

TEST_CASE("opening memory: full, it forgets the least seen candidate, never a judged opening") {
  OpeningMemory memory;
  for (int i = 0; i < OpeningMemory::kCapacity; ++i) {
    const double y = 1.0 * i;
    memory.observe(gap_at({5.0, y + 0.3}, {5.0, y - 0.3}, 0.2), Pose2{});
    if (i > 0) memory.observe(gap_at({5.0, y + 0.3}, {5.0, y - 0.3}, 0.2), Pose2{});
  }
  memory.judge(1, OpeningState::dead_end);
  const int slot = memory.observe(gap_at({-5.0, 0.3}, {-5.0, -0.3}, 2.0), Pose2{});
  CHECK(slot == 0);  // opening 0 had one sighting
  CHECK(memory[1].state == OpeningState::dead_end);
}
