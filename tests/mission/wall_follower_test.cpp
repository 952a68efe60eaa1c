// The alternative escape strategy (the seed's six-phase wall follower, fixed): the narrow exit
// cone, bounded rotations with fallbacks, and closed-loop escapes in generated rooms.
#include "mission/wall_follower.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "map/escape_generator.hpp"
#include "mini_world.hpp"
#include "mission/escape_mission.hpp"
#include "sensing/scan_interpreter.hpp"

using namespace pp;
using namespace pp::mission;
using namespace pp::mission::test;

namespace {

struct Run {
  bool success = false;
  bool past_finish = false;
  double min_clearance = 1e9;
  double longest_still_s = 0.0;
  double max_wall_follow_rotation = 0.0;
  double max_search_rotation = 0.0;
  std::string log;
};

Run run(const Walls& walls, const Pose2& start, const EscapeConfig& cfg, double limit_s,
        const Segment* finish = nullptr, Vec2 inside = {}) {
  EscapeMission mission(cfg);
  Run out;
  Pose2 pose = start, still_ref = start;
  double still_since = 0.0;
  const double dt = 0.05;
  for (int k = 0; k * dt < limit_s; ++k) {
    const double t = k * dt;
    msgs::LaserScan scan = cast_scan(walls, pose, 0.01, k + 1);
    scan.header.stamp_ns = static_cast<int64_t>(std::llround(t * 1e9)) + 1;
    const Pose2 o = compose(inverse(start), pose);
    msgs::Odometry odom;
    odom.x = o.x;
    odom.y = o.y;
    odom.theta = o.theta;
    const EscapeOutput& s = mission.step(scan.header.stamp_ns, scan, odom);
    for (const auto& e : s.events) out.log += std::string(e.text) + "\n";
    if (s.status == MissionStatus::success) {
      out.success = true;
      break;
    }
    pose = integrate(pose, s.twist, dt);
    out.min_clearance = std::min(out.min_clearance, clearance(walls, pose));
    if (norm(position(pose) - position(still_ref)) > 0.03 ||
        std::fabs(wrap_angle(pose.theta - still_ref.theta)) > 0.05) {
      still_ref = pose;
      still_since = t;
    }
    out.longest_still_s = std::max(out.longest_still_s, t - still_since);
  }
  if (finish) out.past_finish = footprint_past(pose, *finish, inside);
  out.max_wall_follow_rotation = mission.wall_follower().max_rotation();
  out.max_search_rotation = mission.max_search_rotation();
  return out;
}

EscapeConfig wall_follow() {
  EscapeConfig c;
  c.strategy = EscapeStrategy::wall_follow;
  return c;
}

}  // namespace

TEST_CASE("wall-follow: the exit cone is 36 beams wide, the seed's 160 never clears in a corridor mouth") {
  // Seen from 0.45 m before a 0.8 m corridor's entrance, facing straight down it: the side walls
  // start 0.4 m to each side.
  const Walls walls = {
      {{0.45, 0.4}, {5.0, 0.4}}, {{0.45, -0.4}, {5.0, -0.4}}, {{0.45, 0.4}, {0.45, 3.0}}, {{0.45, -0.4}, {0.45, -3.0}}};
  sensing::ScanInterpreter interpreter;
  sensing::ScanPoints points;
  interpreter.interpret(cast_scan(walls, Pose2{0, 0, 0}), points);
  const double inc = 4.0 / 999.0;
  CHECK(narrow_cone_free(points, 36, inc, 1.5));
  CHECK_FALSE(narrow_cone_free(points, 160, inc, 1.5));
  // A wall straight ahead blocks the narrow cone too.
  interpreter.interpret(cast_scan(closed_room(2, 2), Pose2{1, 1, 0}), points);
  CHECK_FALSE(narrow_cone_free(points, 36, inc, 1.5));
  CHECK(WallFollowParams{}.exit_cone_beams == 36);
}

TEST_CASE("wall-follow: escapes generated rooms 1-20 without touching a wall") {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const map::GeneratedRoom room = map::generate_escape_room(seed);
    INFO("seed " << seed);
    const Run r = run(room.map.walls, room.start, wall_follow(), 120.0, &room.finish_line,
                      {0.5 * room.room_width, 0.5 * room.room_height});
    INFO(r.log);
    CHECK(r.success);
    CHECK(r.past_finish);
    CHECK(r.min_clearance >= 0.05);
    CHECK(r.longest_still_s < 25.0);
    CHECK(r.max_wall_follow_rotation <= kPi + 0.3 + 0.06);
  }
}

TEST_CASE("no exit: both strategies keep moving with bounded turns and never claim success") {
  const Walls walls = closed_room(4.0, 3.5);
  SECTION("gap strategy") {
    const Run r = run(walls, Pose2{1.0, 1.0, 0.4}, EscapeConfig{}, 200.0);
    INFO(r.log);
    CHECK_FALSE(r.success);
    CHECK(r.min_clearance >= 0.05);
    CHECK(r.longest_still_s < 25.0);
    CHECK(r.max_search_rotation <= EscapeConfig{}.search_angle + 0.05);
    CHECK(r.log.find("relocating: no exit seen in a full turn") != std::string::npos);
  }
  SECTION("wall-follow, falling back to the gap strategy") {
    const Run r = run(walls, Pose2{1.0, 1.0, 0.4}, wall_follow(), 200.0);
    INFO(r.log);
    CHECK_FALSE(r.success);
    CHECK(r.min_clearance >= 0.05);
    CHECK(r.longest_still_s < 25.0);
    CHECK(r.max_wall_follow_rotation <= kPi + 0.3 + 0.06);
    CHECK(r.log.find("wall-follow found no exit: falling back to the gap strategy") != std::string::npos);
    CHECK(r.max_search_rotation <= EscapeConfig{}.search_angle + 0.05);
  }
}

TEST_CASE("escape: strategy names") {
  CHECK(parse_escape_strategy("gap").value() == EscapeStrategy::gap);
  CHECK(parse_escape_strategy("wall-follow").value() == EscapeStrategy::wall_follow);
  auto bad = parse_escape_strategy("spin");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error() == "--strategy: unknown value 'spin' (allowed: gap, wall-follow)");
}
