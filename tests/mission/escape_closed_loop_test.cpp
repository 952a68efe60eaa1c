// Escape closed loop in the test-only mini world: EscapeMission drives out of rooms (three built
// here, twenty from the map module's generator, fifty cluttered ones with an alcove, two boxes and a
// bending corridor) from the laser and perfect odometry alone, without coming within 5 cm of a wall,
// never still for 25 s, within 2 simulated minutes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "map/cluttered_room.hpp"
#include "map/escape_generator.hpp"
#include "mini_world.hpp"
#include "mission/escape_mission.hpp"

using namespace pp;
using namespace pp::mission;
using namespace pp::mission::test;

namespace {

struct Outcome {
  bool success = false;
  bool past_finish = false;
  double time_s = 0.0;
  double min_clearance = 1e9;
  double longest_still_s = 0.0;
  double max_search_rotation = 0.0;
  double max_speed = 0.0;
  double max_turn = 0.0;
  std::string log;
  int dead_ends = 0;
  Pose2 end;
};

Outcome run_escape(const Walls& walls, const Pose2& start, const Segment& finish, Vec2 inside,
                   const EscapeConfig& config = {}, double limit_s = 120.0) {
  EscapeMission mission(config);
  Outcome out;
  Pose2 pose = start;
  const double dt = 0.05;  // 20 Hz
  Pose2 still_ref = pose;
  double still_since = 0.0;
  for (int k = 0; k * dt < limit_s; ++k) {
    const double t = k * dt;
    msgs::LaserScan scan = cast_scan(walls, pose, 0.01, k + 1);
    scan.header.stamp_ns = static_cast<int64_t>(std::llround(t * 1e9)) + 1;
    scan.header.seq = k + 1;
    const Pose2 o = compose(inverse(start), pose);  // odometry starts at 0,0,0
    msgs::Odometry odom;
    odom.x = o.x;
    odom.y = o.y;
    odom.theta = o.theta;
    const EscapeOutput& step = mission.step(scan.header.stamp_ns, scan, odom);
    for (const auto& e : step.events) out.log += std::string(e.text) + "\n";
    if (std::getenv("PICOPILOT_TRACE") && mission.phase() == EscapePhase::corridor && k % 10 == 0) {
      const CorridorDriver& c = mission.corridor();
      char buf[200];
      std::snprintf(buf, sizeof buf, "  t %.1f s %.2f off %.2f w %.2f axis (%.2f %.2f %.2f) cmd (%.2f %.2f %.2f)\n", t,
                    c.progress(), c.offset(), c.width(), c.axis().x, c.axis().y, c.axis().theta, step.twist.vx,
                    step.twist.vy, step.twist.w);
      out.log += buf;
    }
    out.max_speed = std::max(out.max_speed, std::hypot(step.twist.vx, step.twist.vy));
    out.max_turn = std::max(out.max_turn, std::fabs(step.twist.w));
    if (step.status == MissionStatus::success) {
      out.success = true;
      out.time_s = t;
      break;
    }
    pose = integrate(pose, step.twist, dt);
    out.min_clearance = std::min(out.min_clearance, clearance(walls, pose));
    if (norm(position(pose) - position(still_ref)) > 0.03 ||
        std::fabs(wrap_angle(pose.theta - still_ref.theta)) > 0.05) {
      still_ref = pose;
      still_since = t;
    }
    out.longest_still_s = std::max(out.longest_still_s, t - still_since);
  }
  out.past_finish = footprint_past(pose, finish, inside);
  out.end = pose;
  out.max_search_rotation = mission.max_search_rotation();
  for (int i = 0; i < mission.openings().count(); ++i)
    out.dead_ends += mission.openings()[i].state == OpeningState::dead_end ? 1 : 0;
  return out;
}

void check(const Outcome& o, const EscapeConfig& config = {}) {
  INFO(o.log << "ended at (" << o.end.x << ", " << o.end.y << ", " << o.end.theta << ") after " << o.time_s
             << " s, min clearance " << o.min_clearance);
  CHECK(o.success);
  CHECK(o.past_finish);
  CHECK(o.min_clearance >= 0.05);
  CHECK(o.longest_still_s < 25.0);
  CHECK(o.max_search_rotation <= config.search_angle + 0.1);
  CHECK(o.max_speed <= 0.5 + 1e-9);
  CHECK(o.max_turn <= 1.2 + 1e-9);
}

}  // namespace

TEST_CASE("escape closed loop: three built rooms, exits beside, ahead and behind the robot") {
  SECTION("4 x 3 m, 0.5 m corridor north, exit behind the start") {
    const Room r = make_room(4.0, 3.0, Side::north, 2.2, 0.5);
    const Outcome o = run_escape(r.walls, Pose2{1.5, 1.2, -1.4}, r.finish, {2.0, 1.5});
    check(o);
  }
  SECTION("6 x 5 m, 1.0 m corridor east, exit to the side") {
    const Room r = make_room(6.0, 5.0, Side::east, 0.8, 1.0);
    const Outcome o = run_escape(r.walls, Pose2{2.0, 3.5, 1.6}, r.finish, {3.0, 2.5});
    check(o);
  }
  SECTION("3 x 3 m, 1.5 m corridor south, flush with the corner, exit ahead") {
    const Room r = make_room(3.0, 3.0, Side::south, 1.5, 1.5);
    const Outcome o = run_escape(r.walls, Pose2{1.0, 2.0, -1.2}, r.finish, {1.5, 1.5});
    check(o);
  }
}

TEST_CASE("escape closed loop: twenty generated rooms (map::generate_escape_room seeds 1-20)") {
  int escaped = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const map::GeneratedRoom room = map::generate_escape_room(seed);
    INFO("seed " << seed << ": room " << room.room_width << " x " << room.room_height << ", exit wall "
                 << int(room.exit_wall) << " offset " << room.exit_offset << ", corridor " << room.corridor_width
                 << " x " << room.corridor_length << ", start (" << room.start.x << ", " << room.start.y << ", "
                 << room.start.theta << ")");
    const Outcome o =
        run_escape(room.map.walls, room.start, room.finish_line, {0.5 * room.room_width, 0.5 * room.room_height});
    check(o);
    escaped += (o.success && o.past_finish && o.min_clearance >= 0.05) ? 1 : 0;
  }
  CHECK(escaped == 20);
}

TEST_CASE("escape closed loop: fifty cluttered rooms (map::generate_cluttered_room seeds 1-50)") {
  // PICOPILOT_CLUTTERED_SEED=N replays one room.
  const char* one = std::getenv("PICOPILOT_CLUTTERED_SEED");
  const uint64_t first = one ? std::strtoull(one, nullptr, 10) : 1, last = one ? first : 50;
  int escaped = 0;
  for (uint64_t seed = first; seed <= last; ++seed) {
    const map::ClutteredRoom room = map::generate_cluttered_room(seed);
    Walls walls = room.map.walls;
    for (const Pose2& b : room.boxes) {
      const double h = 0.5 * map::kBoxSide;
      const Vec2 c[4] = {transform(b, {h, h}), transform(b, {-h, h}), transform(b, {-h, -h}), transform(b, {h, -h})};
      for (int k = 0; k < 4; ++k) walls.push_back({c[k], c[(k + 1) % 4]});
    }
    INFO("cluttered seed " << seed << ": room " << room.room_width << " x " << room.room_height << ", corridor "
                           << room.corridor_width << " wide, legs " << room.first_leg << " and " << room.second_leg
                           << (room.turns_left ? " turning left" : " turning right"));
    const Outcome o = run_escape(walls, room.start, room.finish_line, room.bend);
    check(o);
    escaped += (o.success && o.past_finish && o.min_clearance >= 0.05 && o.longest_still_s < 25.0) ? 1 : 0;
  }
  CHECK(escaped == static_cast<int>(last - first + 1));
}
