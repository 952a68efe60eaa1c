// Recovery supervisor: a stuck robot climbs the ladder in order with each level's budget and ends in
// failure (never loops); unsafe levels are skipped; real progress resets the ladder; the total budget
// bounds repeated ladders; oscillation is detected; the idle guard moves the robot after 20 s.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "control/recovery_supervisor.hpp"
#include "kinematic_world.hpp"

using namespace pp;
using namespace pp::control;
using pp::testing::KinematicWorld;

namespace {

struct Transition {
  RecoveryLevel level;
  double t;
};

// Drives the supervisor at 20 Hz with a local planner that is stuck (blocked, goal 3 m away, no
// progress), the robot moving only by the supervisor's commands in `world`.
struct StuckLoop {
  KinematicWorld world;
  RecoverySupervisor rs;
  Pose2 pose{0.0, 0.0, 0.0};
  Twist vel;
  double t = 0.0;
  std::vector<Transition> transitions;
  int clears = 0, alternatives = 0;
  Vec2 block_point;
  bool dynamic_near = false;
  double distance = 3.0;
  LocalStatus status = LocalStatus::blocked;
  Twist local_cmd;
  RecoveryOutput last;
  double max_stationary = 0.0;

  explicit StuckLoop(const RecoveryConfig& cfg = {}) : rs(cfg) {}

  void run_until(double t_end) {
    static Vec2 pts[1024];
    for (; t < t_end - 1e-9; t += 0.05) {
      RecoveryInput in;
      in.now_s = t;
      in.pose = pose;
      in.velocity = vel;
      in.goal_id = 1;
      in.local.status = status;
      in.local.distance_to_goal = distance;
      in.local.cmd = local_cmd;
      in.local.speed_cap = 0.5;
      in.local.nearest_dynamic = dynamic_near ? 0.5 : 1e9;
      in.point_count = world.scan(pose, pts, 1024);
      in.points = pts;
      last = rs.step(in);
      if (transitions.empty() || transitions.back().level != last.level) transitions.push_back({last.level, t});
      clears += last.clear_obstacles ? 1 : 0;
      alternatives += last.request_alternative ? 1 : 0;
      if (last.request_alternative) block_point = last.block_point;
      vel = last.override_command ? last.cmd : local_cmd;
      pose = pp::testing::advance(pose, vel, 0.05);
      max_stationary = std::max(max_stationary, last.stationary_s);
    }
  }
};

std::string names(const std::vector<Transition>& ts) {
  std::string s;
  for (const Transition& t : ts) s += std::string(to_string(t.level)) + " ";
  return s;
}

// A box in front (0.5 m ahead) in an otherwise open room.
void box_ahead(KinematicWorld& w) {
  w.walls = {{{0.6, -0.5}, {0.6, 0.5}},   {{0.6, 0.5}, {1.0, 0.5}},  {{1.0, 0.5}, {1.0, -0.5}},
             {{-3.0, -3.0}, {3.0, -3.0}}, {{3.0, -3.0}, {3.0, 3.0}}, {{3.0, 3.0}, {-3.0, 3.0}},
             {{-3.0, 3.0}, {-3.0, -3.0}}};
}

}  // namespace

TEST_CASE("a stuck robot climbs the whole ladder in order, within the budgets, and fails", "[control][recovery]") {
  StuckLoop loop;
  box_ahead(loop.world);
  loop.dynamic_near = true;  // a person stands in the way: the wait level applies
  loop.run_until(200.0);
  const RecoveryConfig& c = loop.rs.config();
  INFO(names(loop.transitions));
  REQUIRE(loop.transitions.size() == 7);
  const RecoveryLevel order[7] = {
      RecoveryLevel::none,     RecoveryLevel::clear_obstacles,   RecoveryLevel::rotate,
      RecoveryLevel::back_off, RecoveryLevel::alternative_route, RecoveryLevel::wait_dynamic,
      RecoveryLevel::failed};
  for (int i = 0; i < 7; ++i) CHECK(loop.transitions[i].level == order[i]);
  // Blocked since t = 0: detection after blocked_s + the dynamic patience.
  const double detect = c.blocked_s + c.dynamic_patience_s;
  CHECK(loop.transitions[1].t == Approx(detect).margin(0.051));
  CHECK(loop.transitions[2].t - loop.transitions[1].t == Approx(c.clear_budget_s).margin(0.051));
  // The rotation ends after one full turn (2 pi at 0.9 rad/s plus the ramp: ~7.1 s) or its budget.
  CHECK(loop.transitions[3].t - loop.transitions[2].t <= c.rotate_budget_s + 0.051);
  CHECK(loop.transitions[3].t - loop.transitions[2].t >= 6.9);
  // Back-off: 0.2 m at 0.1 m/s is about 2 s (its budget is 4 s).
  CHECK(loop.transitions[4].t - loop.transitions[3].t == Approx(2.05).margin(0.15));
  CHECK(loop.transitions[5].t - loop.transitions[4].t == Approx(c.alternative_budget_s).margin(0.051));
  CHECK(loop.transitions[6].t - loop.transitions[5].t == Approx(c.wait_budget_s).margin(0.051));
  CHECK(loop.clears == 1);
  CHECK(loop.alternatives == 1);
  // The block point is the box's face in front of the robot (map frame).
  CHECK(loop.block_point.x == Approx(0.6).margin(0.05));
  CHECK(loop.last.failed);
  CHECK(loop.last.recoveries == 5);
  // The back-off moved the robot away from the box, and never closer than the stop clearance.
  CHECK(loop.world.clearance(loop.pose) >= 0.06);
}

TEST_CASE("levels that are unsafe or do not apply are skipped", "[control][recovery]") {
  // Boxed in: walls 0.27 m from the centre on all sides. Rotating would swing a corner (0.224 m) ...
  // fine, but 0.27 - 0.224 < 0.06: the rotation is not clear. No dynamic object: no wait.
  StuckLoop loop;
  loop.world.walls = {{{-0.17, -0.27}, {0.17, -0.27}},
                      {{0.17, -0.27}, {0.17, 0.27}},
                      {{0.17, 0.27}, {-0.17, 0.27}},
                      {{-0.17, 0.27}, {-0.17, -0.27}}};
  // Body 0.2 x 0.4 inside a 0.34 x 0.54 box: 7 cm on every side. Back-off: nowhere to go.
  loop.run_until(100.0);
  INFO(names(loop.transitions));
  REQUIRE(loop.transitions.size() == 4);
  CHECK(loop.transitions[1].level == RecoveryLevel::clear_obstacles);
  CHECK(loop.transitions[2].level == RecoveryLevel::alternative_route);
  CHECK(loop.transitions[3].level == RecoveryLevel::failed);
  CHECK(loop.last.recoveries == 2);
}

TEST_CASE("real progress resets the ladder, and the total budget still ends it", "[control][recovery]") {
  RecoveryConfig cfg;
  cfg.total_budget_s = 30.0;
  StuckLoop loop(cfg);
  box_ahead(loop.world);
  loop.run_until(cfg.blocked_s + 1.0);  // in clear_obstacles
  REQUIRE(loop.rs.level() == RecoveryLevel::clear_obstacles);
  loop.distance = 2.5;  // 0.5 m of progress
  loop.status = LocalStatus::following;
  loop.run_until(loop.t + 0.1);
  CHECK(loop.rs.level() == RecoveryLevel::none);
  // Stuck again, again, ...: every ladder restarts at the bottom, but the recovery time adds up.
  int ladders = 1;
  double d = 2.5;
  while (loop.rs.level() != RecoveryLevel::failed && loop.t < 600.0) {
    loop.status = LocalStatus::blocked;
    const double t_end = loop.t + 60.0;
    while (loop.t < t_end && loop.rs.level() != RecoveryLevel::alternative_route &&
           loop.rs.level() != RecoveryLevel::failed) {
      loop.run_until(loop.t + 0.05);
    }
    if (loop.rs.level() == RecoveryLevel::failed) break;
    d -= 0.3;  // progress on the other route
    loop.distance = d;
    loop.status = LocalStatus::following;
    loop.run_until(loop.t + 0.1);
    CHECK(loop.rs.level() == RecoveryLevel::none);
    ++ladders;
  }
  CHECK(loop.rs.level() == RecoveryLevel::failed);
  CHECK(loop.last.recovery_time_s == Approx(30.0).margin(0.051));
  CHECK(ladders >= 2);
  CHECK(loop.t < 200.0);
}

TEST_CASE("command reversals without progress count as stuck before the no-progress window", "[control][recovery]") {
  StuckLoop loop;
  box_ahead(loop.world);
  loop.status = LocalStatus::following;
  loop.local_cmd = {0.05, 0.0, 0.0};
  // The local planner dithers: forward, back, forward, ... every 0.5 s; the goal does not get closer.
  for (int k = 0; k < 16 && loop.rs.level() == RecoveryLevel::none; ++k) {
    loop.local_cmd.vx = k % 2 ? -0.05 : 0.05;
    loop.run_until(loop.t + 0.5);
  }
  CHECK(loop.rs.level() == RecoveryLevel::clear_obstacles);
  // 6 reversals take 3 s, the window also wants 3 s without progress: well before 8 s.
  REQUIRE(loop.transitions.size() >= 2);
  CHECK(loop.transitions[1].t == Approx(3.0).margin(0.051));
}

TEST_CASE("a new goal resets the supervisor", "[control][recovery]") {
  RecoverySupervisor rs;
  RecoveryInput in;
  in.goal_id = 1;
  in.local.status = LocalStatus::blocked;
  in.local.distance_to_goal = 3.0;
  RecoveryOutput out;
  for (double t = 0.0; t < 4.0; t += 0.05) {
    in.now_s = t;
    out = rs.step(in);
  }
  REQUIRE(out.level == RecoveryLevel::clear_obstacles);
  in.goal_id = 2;
  in.now_s = 4.05;
  out = rs.step(in);
  CHECK(out.level == RecoveryLevel::none);
  CHECK(out.recoveries == 0);
}

TEST_CASE("idle guard: after 20 s standing still the robot moves forward 5 cm", "[control][idle]") {
  StuckLoop loop;
  loop.world.walls = {
      {{-3.0, -3.0}, {3.0, -3.0}}, {{3.0, -3.0}, {3.0, 3.0}}, {{3.0, 3.0}, {-3.0, 3.0}}, {{-3.0, 3.0}, {-3.0, -3.0}}};
  RecoverySupervisor& rs = loop.rs;
  (void)rs;
  // No goal: waiting (e.g. for localization); nothing else moves the robot.
  static Vec2 pts[1024];
  double first_nudge = -1.0;
  double max_still = 0.0;
  for (double t = 0.0; t < 70.0; t += 0.05) {
    RecoveryInput in;
    in.now_s = t;
    in.pose = loop.pose;
    in.velocity = loop.vel;
    in.goal_active = false;
    in.point_count = loop.world.scan(loop.pose, pts, 1024);
    in.points = pts;
    const RecoveryOutput out = loop.rs.step(in);
    if (out.nudging && first_nudge < 0.0) first_nudge = t;
    max_still = std::max(max_still, out.stationary_s);
    loop.vel = out.override_command ? out.cmd : Twist{};
    loop.pose = pp::testing::advance(loop.pose, loop.vel, 0.05);
  }
  CHECK(first_nudge == Approx(20.0).margin(0.051));
  CHECK(max_still <= 20.0 + 0.05 + 1e-9);  // detected within one cycle
  CHECK(max_still < 25.0);
  // Three nudges in 70 s (at about 20, 40.7 and 61.4 s), each about 5 cm forward.
  CHECK(loop.pose.x == Approx(0.15).margin(0.02));
  CHECK(loop.pose.y == Approx(0.0).margin(1e-9));
}

TEST_CASE("idle guard: blocked in front, it nudges sideways, and never into an obstacle", "[control][idle]") {
  KinematicWorld world;
  world.walls = {{{0.15, -1.0}, {0.15, 1.0}}};  // 5 cm in front of the body
  RecoverySupervisor rs;
  Pose2 pose;
  Twist vel;
  static Vec2 pts[1024];
  bool nudged = false;
  for (double t = 0.0; t < 22.0; t += 0.05) {
    RecoveryInput in;
    in.now_s = t;
    in.pose = pose;
    in.velocity = vel;
    in.goal_active = false;
    in.point_count = world.scan(pose, pts, 1024);
    in.points = pts;
    const RecoveryOutput out = rs.step(in);
    nudged = nudged || out.nudging;
    vel = out.override_command ? out.cmd : Twist{};
    pose = pp::testing::advance(pose, vel, 0.05);
  }
  CHECK(nudged);
  CHECK(pose.x == Approx(0.0).margin(1e-9));
  CHECK(std::fabs(pose.y) == Approx(0.05).margin(0.01));
  CHECK(world.clearance(pose) == Approx(0.05).margin(1e-6));
}
