// Planning and control together on the shipped hospital map, in a kinematic loop: the costmap fed
// by the laser (ray-traced, with door inference), replanning when the path is blocked, the local
// planner and the recovery supervisor in the loop. An unknown box, a door closed on a route, and a
// person walking the hallway; every cabinet is visited in a shuffled order.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "control/local_planner.hpp"
#include "control/recovery_supervisor.hpp"
#include "control/scan_points.hpp"
#include "kinematic_world.hpp"
#include "map/map.hpp"
#include "planning/costmap.hpp"
#include "planning/global_planner.hpp"
#include "planning/path_check.hpp"
#include "planning/route_block.hpp"
#include "sensing/blind_points.hpp"
#include "sensing/scan_memory.hpp"

using namespace pp;
using namespace pp::planning;
using namespace pp::control;
using namespace pp::sensing;

namespace {

void add_box(std::vector<Segment>& walls, Vec2 c, double half) {
  const Vec2 a{c.x - half, c.y - half}, b{c.x + half, c.y - half}, d{c.x + half, c.y + half}, e{c.x - half, c.y + half};
  walls.push_back({a, b});
  walls.push_back({b, d});
  walls.push_back({d, e});
  walls.push_back({e, a});
}

// A scan message from the kinematic world's ideal laser (no return = 0, as the original simulator).
void make_scan(testing::KinematicWorld& world, const Pose2& pose, msgs::LaserScan& scan) {
  static Vec2 pts[2048];
  msgs::set_pico_geometry(scan);
  for (int i = 0; i < robot::kLaserBeams; ++i) scan.ranges[i] = 0.0f;
  // The world returns points in beam order, skipping no-returns: recover each point's beam.
  const uint32_t n = world.scan(pose, pts, 1024);
  for (uint32_t k = 0; k < n; ++k) {
    const double a = std::atan2(pts[k].y, pts[k].x);
    const int i = static_cast<int>(std::lround((a - robot::kLaserAngleMin) / robot::kLaserAngleIncrement));
    if (i >= 0 && i < robot::kLaserBeams) scan.ranges[i] = static_cast<float>(norm(pts[k]));
  }
}

}  // namespace

TEST_CASE("hospital: all cabinets in a shuffled order past a box, a closed door and a walking person",
          "[planning][navigation]") {
  auto loaded = map::load_map(std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json");
  REQUIRE(loaded.ok());
  const map::Map& m = *loaded;
  REQUIRE(m.cabinets.size() == 7);
  REQUIRE(m.doors.size() > 1);

  Costmap cm(map::rasterize(m, 0.05, 0.5, false));
  for (int d = 0; d < static_cast<int>(m.doors.size()); ++d) cm.add_door(map::door_segments(m, d));
  cm.update(0.0);
  GlobalPlanner planner(cm.spec());
  LocalPlanner lp;
  RecoverySupervisor rs;
  ScanMemory memory;

  // The true world: the map's walls, door 1 closed (unknown to the costmap), a box in the hallway.
  const std::vector<Segment> statics = map::static_segments(m);
  std::vector<Segment> fixed = statics;
  const int closed_door = 1;
  for (const Segment& s : map::door_segments(m, closed_door)) fixed.push_back(s);
  add_box(fixed, {3.3, 1.5}, 0.15);
  testing::KinematicWorld world;
  world.noise = 0.01;

  // A person shuttling along the hallway's right side (x = 3.75) between y = -1 and y = 5 at 0.4 m/s.
  auto person_at = [](double t) {
    const double p = std::fmod(0.4 * t, 12.0);
    return Vec2{3.75, p < 6.0 ? -1.0 + p : 5.0 - (p - 6.0)};
  };
  msgs::Obstacles obstacles;
  obstacles.count = 1;
  obstacles.items[0].length = obstacles.items[0].width = 0.3;
  obstacles.items[0].dynamic = true;

  msgs::Path path;
  msgs::LaserScan scan;
  static Vec2 pts[2048];
  Pose2 pose{3.25, -2.5, 1.0};  // in the start area
  Twist vel;
  double t = 0.0, max_still = 0.0, min_clear = 1e9, max_speed_near_person = 0.0;
  uint32_t path_seq = 0;
  const int order[7] = {3, 0, 5, 1, 6, 2, 4};
  int visited = 0;
  for (int goal_id = 1; goal_id <= 7; ++goal_id) {
    const map::Cabinet& cab = m.cabinets[order[goal_id - 1]];
    const Pose2 goal = cab.target;
    lp.reset();
    path.count = 0;
    double last_plan = -1e9;
    LocalStatus status = LocalStatus::idle;
    RecoveryOutput ro;
    const double t_start = t;
    for (int k = 0; t - t_start < 120.0; ++k, t += 0.05) {
      // World and sensors.
      const Vec2 person = person_at(t);
      world.walls = fixed;
      add_box(world.walls, person, 0.15);
      make_scan(world, pose, scan);
      obstacles.items[0].x = person.x;
      obstacles.items[0].y = person.y;
      obstacles.items[0].vy = std::fmod(0.4 * t, 12.0) < 6.0 ? 0.4 : -0.4;
      // Planning at 10 Hz: laser into the costmap, replan when blocked, without a path, or every 3 s.
      if (k % 2 == 0) {
        cm.mark_scan(pose, scan, t);
        cm.update(t);
        const Projection pr = lp.path().project(position(pose), 0.0, lp.path().length());
        uint32_t from = 0;
        for (uint32_t i = 0; i < path.count; ++i) {
          if (norm(position(path.poses[i]) - pr.point) < 0.15) {
            from = i;
            break;
          }
        }
        const bool blocked = path.count == 0 || path_blocked(path, cm, from);
        if (ro.request_alternative) {
          block_route_at(cm, ro.block_point, t);
          cm.update(t);
        }
        if (blocked || ro.request_alternative || t - last_plan > 3.0) {
          const PlanResult r = planner.plan(cm, pose, goal, path);
          if (r.status != PlanStatus::ok && r.status != PlanStatus::approach) path.count = 0;
          lp.set_path(path);
          ++path_seq;
          last_plan = t;
        }
      }
      // Control at 20 Hz.
      LocalInput in;
      in.pose = pose;
      in.velocity = vel;
      in.goal = goal;
      in.point_count = scan_to_points(scan, pts, 1024);
      // Behind the robot the laser is blind: the map's walls and remembered returns stand in.
      memory.update(pose, scan, t);
      append_blind_points(pose, BlindSector{}, statics.data(), static_cast<uint32_t>(statics.size()), nullptr, 0, pts,
                          &in.point_count, 2048);
      memory.append_blind(pose, BlindSector{}, pts, &in.point_count, 2048);
      in.points = pts;
      in.obstacles = &obstacles;
      in.dt = 0.05;
      const LocalOutput out = lp.step(in);
      status = out.status;
      RecoveryInput ri;
      ri.now_s = t;
      ri.pose = pose;
      ri.velocity = vel;
      ri.goal_id = goal_id;
      ri.path_seq = path_seq;
      ri.local = out;
      ri.points = pts;
      ri.point_count = in.point_count;
      ro = rs.step(ri);
      if (ro.clear_obstacles) cm.clear_obstacles();
      vel = ro.override_command ? ro.cmd : out.cmd;
      if (out.nearest_dynamic <= robot::kDynamicRadius)
        max_speed_near_person = std::max(max_speed_near_person, speed(vel));
      pose = testing::advance(pose, vel, 0.05);
      world.walls = fixed;
      min_clear = std::min(min_clear, world.clearance(pose));
      max_still = std::max(max_still, ro.stationary_s);
      if (status == LocalStatus::arrived) break;
    }
    INFO("cabinet " << cab.index << " at t = " << t);
    CHECK(status == LocalStatus::arrived);
    CHECK(map::in_visit_square(cab, position(pose)));
    CHECK(std::fabs(wrap_angle(pose.theta - goal.theta)) <= 2.0 * kPi / 180.0);
    visited += status == LocalStatus::arrived ? 1 : 0;
  }
  CHECK(visited == 7);
  CHECK(min_clear >= 0.05);
  CHECK(max_speed_near_person <= robot::kMaxSpeedNearDynamic + 1e-9);
  CHECK(max_still < 25.0);
  CHECK(cm.door_closed(closed_door));  // learnt from the laser
  CHECK(t < 600.0);
}
