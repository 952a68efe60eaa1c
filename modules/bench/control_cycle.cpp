// LocalPlanner::step on full 1000-beam scans in closed loop: a 1.5 m hallway with a 0.9 m door
// into a room, a box and a person walking, driven from the hallway into the room to a goal facing
// a cabinet; then a corridor 8 cm wider than the body on each side (the sweeps' worst case). Also
// RecoverySupervisor::step and ScanMemory::update. Uses the control tests' kinematic world.
#include <algorithm>
#include <cmath>

#include "bench/module_cycles.hpp"
#include "bench/thread_cpu.hpp"
#include "control/local_planner.hpp"
#include "control/recovery_supervisor.hpp"
#include "kinematic_world.hpp"
#include "sensing/scan_memory.hpp"

namespace pp::bench {

namespace {

using namespace pp::control;
using pp::sensing::BlindSector;
using pp::sensing::ScanMemory;

// Polyline path through the given points, 10 cm spacing.
msgs::Path polyline(const std::vector<Pose2>& corners) {
  msgs::Path p;
  uint32_t n = 0;
  for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
    const Vec2 a = position(corners[i]), b = position(corners[i + 1]);
    const int k = std::max(1, static_cast<int>(norm(b - a) / 0.1));
    const double h = std::atan2(b.y - a.y, b.x - a.x);
    for (int j = 0; j < k && n < msgs::Path::kMaxPoses - 1; ++j) {
      const Vec2 q = a + (static_cast<double>(j) / k) * (b - a);
      p.poses[n++] = {q.x, q.y, h};
    }
  }
  p.poses[n++] = corners.back();
  p.count = n;
  return p;
}

std::vector<double> ms(std::vector<double> us) {
  for (double& v : us) v /= 1000.0;
  return us;
}

}  // namespace

// Long on purpose, as every benchmark runner here: set up, measure and report in the order they
// run, so the measurement can be checked by reading it once.
// NOLINTNEXTLINE(readability-function-size)
Section run_control_cycle(const ModuleOptions& o) {
  Section s;
  s.name = "control";
  s.title = "control: one local planner cycle, 1000 beams, closed loop";
  testing::KinematicWorld world;
  world.noise = 0.01;
  // Hallway y in [-0.75, 0.75] along x in [0, 8]; a door (0.9 m) in the upper wall at x in [5, 5.9]
  // into a room y in [0.75, 3.75]; a cabinet at the room's top wall.
  world.walls = {{{0.0, -0.75}, {8.0, -0.75}}, {{0.0, 0.75}, {5.0, 0.75}},   {{5.9, 0.75}, {8.0, 0.75}},
                 {{0.0, -0.75}, {0.0, 0.75}},  {{8.0, -0.75}, {8.0, 0.75}},  {{4.0, 0.75}, {4.0, 3.75}},
                 {{8.0, 0.75}, {8.0, 3.75}},   {{4.0, 3.75}, {8.0, 3.75}},   {{5.25, 3.35}, {5.65, 3.35}},
                 {{5.25, 3.35}, {5.25, 3.75}}, {{5.65, 3.35}, {5.65, 3.75}}, {{2.5, -0.75}, {2.5, -0.45}},
                 {{2.5, -0.45}, {2.8, -0.45}}, {{2.8, -0.45}, {2.8, -0.75}}};
  const Pose2 goal{5.45, 3.05, kPi / 2};
  const msgs::Path path =
      polyline({{0.5, 0.0, 0.0}, {2.65, 0.1, 0.0}, {5.45, 0.0, 0.0}, {5.45, 1.2, kPi / 2}, {5.45, 2.6, kPi / 2}});
  msgs::Obstacles obs;
  obs.count = 1;
  obs.items[0].length = obs.items[0].width = 0.4;
  obs.items[0].dynamic = true;

  LocalPlanner lp;
  RecoverySupervisor rs;
  ScanMemory memory;
  msgs::LaserScan scan;
  Timing step, recovery, mem;
  static Vec2 pts[2048];
  int arrived = 0, runs = 0;
  const std::size_t budget = std::max<std::size_t>(o.samples, 10);
  for (int run = 0; run < 10 && step.wall_us.size() < budget; ++run) {
    lp.reset();
    lp.set_path(path);
    rs.reset(0.0);
    Pose2 pose{0.5, 0.0, 0.0};
    Twist vel;
    ++runs;
    for (double t = 0.0; t < 60.0 && step.wall_us.size() < budget; t += 0.05) {
      // The person walks the hallway towards the robot, then away (a shuttle).
      const double phase = std::fmod(t * 0.4, 12.0);
      obs.items[0].x = phase < 6.0 ? 7.5 - phase : 1.5 + (phase - 6.0);
      obs.items[0].y = -0.35;
      obs.items[0].vx = phase < 6.0 ? -0.4 : 0.4;
      LocalInput in;
      in.pose = pose;
      in.velocity = vel;
      in.goal = goal;
      in.point_count = world.scan(pose, pts, 1024);
      // The same returns as a scan message, for the memory.
      msgs::set_pico_geometry(scan);
      for (int i = 0; i < robot::kLaserBeams; ++i) scan.ranges[i] = 0.0f;
      for (uint32_t k = 0; k < in.point_count; ++k) {
        const int i =
            static_cast<int>(std::lround((std::atan2(pts[k].y, pts[k].x) + 2.0) / robot::kLaserAngleIncrement));
        if (i >= 0 && i < robot::kLaserBeams) scan.ranges[i] = static_cast<float>(norm(pts[k]));
      }
      mem.measure([&] {
        memory.update(pose, scan, t);
        memory.append_blind(pose, BlindSector{}, pts, &in.point_count, 2048);
      });
      in.points = pts;
      in.obstacles = &obs;
      in.dt = 0.05;
      LocalOutput out;
      step.measure([&] { out = lp.step(in); });
      RecoveryInput ri;
      ri.now_s = t;
      ri.pose = pose;
      ri.velocity = vel;
      ri.local = out;
      ri.points = pts;
      ri.point_count = in.point_count;
      RecoveryOutput ro;
      recovery.measure([&] { ro = rs.step(ri); });
      vel = ro.override_command ? ro.cmd : out.cmd;
      pose = testing::advance(pose, vel, 0.05);
      if (out.status == LocalStatus::arrived) {
        ++arrived;
        break;
      }
    }
  }
  // Worst case for the sweeps: a corridor only 0.56 m wide (8 cm beside the body), where every
  // trajectory runs close to the walls for its whole horizon.
  Timing narrow_t;
  double reached_x = 0.0;
  {
    testing::KinematicWorld narrow;
    narrow.noise = 0.01;
    narrow.walls = {{{-1.0, -0.28}, {8.0, -0.28}}, {{-1.0, 0.28}, {8.0, 0.28}}};
    LocalPlanner lp2;
    lp2.set_path(polyline({{0.0, 0.0, 0.0}, {6.0, 0.0, 0.0}}));
    Pose2 pose;
    Twist vel;
    for (double t = 0.0; t < 30.0 && narrow_t.wall_us.size() < budget; t += 0.05) {
      LocalInput in;
      in.pose = pose;
      in.velocity = vel;
      in.goal = {6.0, 0.0, 0.0};
      in.point_count = narrow.scan(pose, pts, 1024);
      in.points = pts;
      in.dt = 0.05;
      LocalOutput out;
      narrow_t.measure([&] { out = lp2.step(in); });
      vel = out.cmd;
      pose = testing::advance(pose, vel, 0.05);
      if (out.status == LocalStatus::arrived) break;
    }
    reached_x = pose.x;
  }
  s.series.push_back(make_series("local_planner", "local planner cycle, hallway to cabinet", ms(step.wall_us), "ms"));
  s.series.push_back(
      make_series("local_planner_cpu", "local planner cycle, hallway to cabinet", ms(step.cpu_us), "ms", "cpu time"));
  s.series.push_back(make_series("local_planner_narrow", "local planner cycle, 8 cm each side (worst case)",
                                 ms(narrow_t.wall_us), "ms"));
  s.series.push_back(make_series("local_planner_narrow_cpu", "local planner cycle, 8 cm each side (worst case)",
                                 ms(narrow_t.cpu_us), "ms", "cpu time"));
  s.series.push_back(make_series("recovery", "recovery supervisor step", std::move(recovery.cpu_us), "us", "cpu time"));
  s.series.push_back(
      make_series("scan_memory", "scan memory update + blind points", std::move(mem.cpu_us), "us", "cpu time"));
  s.info = {
      {"runs", runs}, {"arrived", arrived}, {"narrow_reached_x_m", reached_x}, {"scan_memory_points", memory.size()}};
  return s;
}

}  // namespace pp::bench
