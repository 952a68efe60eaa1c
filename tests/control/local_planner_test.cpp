// Local planner: motion limits hold over random inputs, it stops before a wall it was told to drive
// through, follows a straight path, reaches an exact goal pose, slows near dynamic objects, and gets
// out of the way of a person walking at it head-on or overtaking it in a corridor.
#include "control/local_planner.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "control/scan_points.hpp"
#include "kinematic_world.hpp"

using namespace pp;
using namespace pp::control;
using pp::testing::advance;
using pp::testing::KinematicWorld;

namespace {

msgs::Path straight_path(Vec2 a, Vec2 b, double theta_end, double spacing = 0.1) {
  msgs::Path p;
  const double len = norm(b - a);
  const int n = std::max(2, static_cast<int>(std::ceil(len / spacing)) + 1);
  const double heading = std::atan2(b.y - a.y, b.x - a.x);
  for (int i = 0; i < n; ++i) {
    const Vec2 q = a + (static_cast<double>(i) / (n - 1)) * (b - a);
    p.poses[i] = {q.x, q.y, i + 1 == n ? theta_end : heading};
  }
  p.count = n;
  p.status = msgs::PathStatus::valid;
  return p;
}

struct RunResult {
  LocalStatus status = LocalStatus::idle;
  Pose2 pose;
  double min_clearance = 1e9;
  double max_speed = 0.0;
  double time = 0.0;
  Twist last;
};

// Closed loop at 20 Hz until arrived (or the time is up).
RunResult run(KinematicWorld& world, LocalPlanner& lp, Pose2 pose, const Pose2& goal, double t_max,
              const msgs::Obstacles* obstacles = nullptr) {
  RunResult r;
  Twist vel;
  static Vec2 pts[1024];
  const double dt = 0.05;
  for (double t = 0.0; t < t_max; t += dt) {
    LocalInput in;
    in.pose = pose;
    in.velocity = vel;
    in.goal = goal;
    in.point_count = world.scan(pose, pts, 1024);
    in.points = pts;
    in.obstacles = obstacles;
    in.dt = dt;
    const LocalOutput out = lp.step(in);
    r.status = out.status;
    vel = out.cmd;
    pose = advance(pose, vel, dt);
    r.min_clearance = std::min(r.min_clearance, world.clearance(pose));
    r.max_speed = std::max(r.max_speed, speed(vel));
    r.time = t;
    if (out.status == LocalStatus::arrived) break;
  }
  r.pose = pose;
  r.last = vel;
  return r;
}

}  // namespace

TEST_CASE("limit_twist: acceleration, speed magnitude, turn rate, cap, non-finite", "[control][limits]") {
  MotionLimits lim;  // 0.5 m/s, 1.2 rad/s, 1 m/s^2, 3 rad/s^2
  // From rest towards (0.5, 0.5): one 0.05 s step moves 0.05 m/s along the diagonal.
  Twist t = limit_twist({0.5, 0.5, 2.0}, {}, 0.05, lim, 0.5);
  CHECK(t.vx == Approx(0.05 / std::sqrt(2.0)));
  CHECK(t.vy == Approx(0.05 / std::sqrt(2.0)));
  CHECK(t.w == Approx(0.15));
  // Long dt: the magnitude, not each component, is clipped to 0.5; w to 1.2.
  t = limit_twist({0.5, 0.5, 2.0}, {}, 10.0, lim, 0.5);
  CHECK(speed(t) == Approx(0.5));
  CHECK(t.vx == Approx(t.vy));
  CHECK(t.w == Approx(1.2));
  // A cap below the current speed wins over the deceleration limit.
  t = limit_twist({0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}, 0.05, lim, 0.3);
  CHECK(speed(t) == Approx(0.3));
  CHECK(limit_twist({NAN, 0.0, 0.0}, {0.1, 0.0, 0.0}, 0.05, lim, 0.5).vx == 0.0);
}

TEST_CASE("footprint distances and the exact arc of a constant twist", "[control][limits]") {
  const Footprint f;
  CHECK(distance_to_footprint(f, {0.0, 0.0}) == 0.0);
  CHECK(distance_to_footprint(f, {0.3, 0.0}) == Approx(0.2));
  CHECK(distance_to_footprint(f, {0.0, -0.5}) == Approx(0.3));
  CHECK(distance_to_footprint(f, {0.13, 0.24}) == Approx(0.05));  // off the corner (0.1, 0.2)
  CHECK(f.circumradius() == Approx(std::hypot(0.1, 0.2)));
  const Vec2 pts[2] = {{1.0, 0.0}, {0.0, 1.0}};
  CHECK(footprint_clearance(f, {0.5, 0.0, 0.0}, pts, 2, 5.0) == Approx(0.4));
  CHECK(footprint_clearance(f, {0.5, 0.0, kPi / 2}, pts, 2, 5.0) == Approx(0.3));  // turned: 0.2 half-width along x
  CHECK(footprint_clearance(f, {0.5, 0.0, 0.0}, pts, 2, 0.1) == Approx(0.1));      // capped
  // Holding (0.3, 0.1, 0.8) for 2 s equals integrating it in small steps.
  const Twist v{0.3, 0.1, 0.8};
  Pose2 num;
  for (int i = 0; i < 20000; ++i) num = compose(num, {v.vx * 1e-4, v.vy * 1e-4, v.w * 1e-4});
  const Pose2 exact = integrate_twist(v, 2.0);
  CHECK(exact.x == Approx(num.x).margin(1e-4));
  CHECK(exact.y == Approx(num.y).margin(1e-4));
  CHECK(exact.theta == Approx(1.6));
}

TEST_CASE("scan_to_points drops no-return beams", "[control][limits]") {
  msgs::LaserScan s;
  s.angle_min = -1.0;
  s.angle_increment = 1.0;
  s.range_min = 0.01f;
  s.range_max = 10.0f;
  s.count = 3;
  s.ranges[0] = 0.0f;  // no return (the original simulator's "nothing")
  s.ranges[1] = 2.0f;  // straight ahead
  s.ranges[2] = NAN;
  Vec2 out[3];
  REQUIRE(scan_to_points(s, out, 3) == 1);
  CHECK(out[0].x == Approx(2.0));
  CHECK(out[0].y == Approx(0.0).margin(1e-12));
}

TEST_CASE("every limit holds over many random inputs", "[control][limits]") {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  LocalPlanner lp;
  const LocalPlannerConfig& cfg = lp.config();
  static Vec2 pts[1024];
  int capped = 0, checked = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    KinematicWorld world;
    for (int k = 0; k < 6; ++k) {
      const Vec2 a{3.0 * u(rng), 3.0 * u(rng)};
      world.walls.push_back({a, a + Vec2{1.5 * u(rng), 1.5 * u(rng)}});
    }
    const Pose2 pose{0.0, 0.0, kPi * u(rng)};
    if (world.clearance(pose) < 0.06) continue;
    if (trial % 7 == 0) lp.reset();
    const Vec2 goal_p{4.0 * u(rng), 4.0 * u(rng)};
    lp.set_path(straight_path({0.2 * u(rng), 0.2 * u(rng)}, goal_p, u(rng)));
    msgs::Obstacles obs;
    obs.count = trial % 3 == 0 ? 0 : 2;
    for (uint32_t i = 0; i < obs.count; ++i) {
      obs.items[i].x = 1.5 * u(rng);
      obs.items[i].y = 1.5 * u(rng);
      obs.items[i].vx = 0.5 * u(rng);
      obs.items[i].vy = 0.5 * u(rng);
      obs.items[i].length = obs.items[i].width = 0.4;
      obs.items[i].dynamic = true;
    }
    // Current velocity within the limits, in any direction.
    const double vmag = 0.5 * std::fabs(u(rng)), vdir = kPi * u(rng);
    const Twist vel{vmag * std::cos(vdir), vmag * std::sin(vdir), 1.2 * u(rng)};
    LocalInput in;
    in.pose = pose;
    in.velocity = vel;
    in.goal = {goal_p.x, goal_p.y, kPi * u(rng)};
    in.point_count = world.scan(pose, pts, 1024);
    in.points = pts;
    in.obstacles = &obs;
    in.dt = trial % 2 ? 0.05 : 0.033;
    const LocalOutput out = lp.step(in);
    ++checked;
    const Twist& c = out.cmd;
    REQUIRE(std::isfinite(c.vx));
    REQUIRE(std::isfinite(c.vy));
    REQUIRE(std::isfinite(c.w));
    CHECK(speed(c) <= robot::kMaxSpeed + 1e-9);
    CHECK(std::fabs(c.w) <= robot::kMaxTurnRate + 1e-9);
    CHECK(speed(c) <= out.speed_cap + 1e-9);
    CHECK(std::fabs(c.w - vel.w) <= cfg.limits.turn_accel * in.dt + 1e-9);
    if (speed(vel) <= out.speed_cap + 1e-12) {
      CHECK(std::hypot(c.vx - vel.vx, c.vy - vel.vy) <= cfg.limits.accel * in.dt + 1e-9);
    } else {
      // The cap forced a faster deceleration: by no more than the excess over the cap.
      CHECK(std::hypot(c.vx - vel.vx, c.vy - vel.vy) <= cfg.limits.accel * in.dt + (speed(vel) - out.speed_cap) + 1e-9);
    }
    if (out.nearest_dynamic <= robot::kDynamicRadius) {
      ++capped;
      CHECK(speed(c) <= robot::kMaxSpeedNearDynamic + 1e-9);
    }
  }
  CHECK(checked > 1000);
  CHECK(capped > 100);
}

TEST_CASE("stops before a wall across its path: the body never gets within 5 cm", "[control][stop]") {
  for (double noise : {0.0, 0.01}) {
    KinematicWorld world;
    world.noise = noise;
    world.walls = {{{2.0, -2.0}, {2.0, 2.0}}};  // unknown to the planner: the path goes through it
    LocalPlanner lp;
    lp.set_path(straight_path({0.0, 0.0}, {4.0, 0.0}, 0.0));
    const RunResult r = run(world, lp, {0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, 15.0);
    INFO("noise " << noise);
    CHECK(r.max_speed > 0.45);  // it did drive at speed towards the wall
    CHECK(r.min_clearance >= 0.05);
    CHECK(r.min_clearance <= 0.15);  // and got reasonably close before stopping
    CHECK(speed(r.last) == Approx(0.0).margin(1e-9));
    CHECK(r.status == LocalStatus::blocked);
  }
}

TEST_CASE("stops before an obstacle while sliding sideways and turning", "[control][stop]") {
  KinematicWorld world;
  world.walls = {{{1.2, 0.6}, {1.6, 0.6}},
                 {{1.6, 0.6}, {1.6, 1.0}},
                 {{1.6, 1.0}, {1.2, 1.0}},
                 {{1.2, 1.0}, {1.2, 0.6}}};  // a box on the diagonal route
  LocalPlanner lp;
  lp.set_path(straight_path({0.0, 0.0}, {3.0, 1.6}, 0.0));
  const RunResult r = run(world, lp, {0.0, 0.0, -1.0}, {3.0, 1.6, 0.0}, 20.0);
  CHECK(r.min_clearance >= 0.05);
}

TEST_CASE("follows a straight corridor path from an offset start", "[control][follow]") {
  KinematicWorld world;
  world.walls = {{{-1.0, -0.75}, {6.0, -0.75}}, {{-1.0, 0.75}, {6.0, 0.75}}};
  LocalPlanner lp;
  lp.set_path(straight_path({0.0, 0.0}, {5.0, 0.0}, 0.0));
  Pose2 pose{0.0, 0.25, 0.4};
  Twist vel;
  static Vec2 pts[1024];
  double max_dev_after = 0.0, min_clear = 1e9, max_v = 0.0;
  LocalStatus status = LocalStatus::idle;
  double t = 0.0;
  for (; t < 30.0 && status != LocalStatus::arrived; t += 0.05) {
    LocalInput in;
    in.pose = pose;
    in.velocity = vel;
    in.goal = {5.0, 0.0, 0.0};
    in.point_count = world.scan(pose, pts, 1024);
    in.points = pts;
    in.dt = 0.05;
    const LocalOutput out = lp.step(in);
    status = out.status;
    vel = out.cmd;
    pose = advance(pose, vel, 0.05);
    min_clear = std::min(min_clear, world.clearance(pose));
    max_v = std::max(max_v, speed(vel));
    if (pose.x > 1.5 && pose.x < 4.0) max_dev_after = std::max(max_dev_after, std::fabs(pose.y));
  }
  CHECK(status == LocalStatus::arrived);
  CHECK(max_dev_after < 0.05);  // on the line once converged
  CHECK(max_v == Approx(0.5).margin(0.01));
  CHECK(min_clear > 0.25);  // the start pose's clearance is 0.277
  CHECK(t < 14.0);          // 5 m at up to 0.5 m/s plus acceleration and the final approach
}

TEST_CASE("reaches an exact goal pose: within 3 cm and 2 degrees, stopped", "[control][final]") {
  KinematicWorld world;
  world.walls = {
      {{-1.0, -1.0}, {4.0, -1.0}}, {{4.0, -1.0}, {4.0, 3.0}}, {{4.0, 3.0}, {-1.0, 3.0}}, {{-1.0, 3.0}, {-1.0, -1.0}}};
  for (double theta_goal : {2.0, -2.8, 0.0}) {
    LocalPlanner lp;
    const Pose2 goal{2.5, 1.5, theta_goal};
    lp.set_path(straight_path({0.0, 0.0}, {2.5, 1.5}, theta_goal));
    const RunResult r = run(world, lp, {0.0, 0.0, 0.0}, goal, 40.0);
    INFO("goal heading " << theta_goal);
    REQUIRE(r.status == LocalStatus::arrived);
    CHECK(norm(position(r.pose) - position(goal)) <= 0.03);
    CHECK(std::fabs(wrap_angle(r.pose.theta - goal.theta)) <= 2.0 * kPi / 180.0);
    CHECK(speed(r.last) <= 0.02);
    CHECK(r.min_clearance > 0.05);
  }
}

TEST_CASE("final approach from an approach point to a goal close to a cabinet", "[control][final]") {
  // The cabinet's front is at x = 2.0; the goal faces it with the body's front 10 cm from it. The
  // global path ended 0.5 m short (at the approach point).
  KinematicWorld world;
  world.walls = {{{2.0, -0.2}, {2.0, 0.2}},  {{2.0, 0.2}, {2.4, 0.2}},    {{2.4, 0.2}, {2.4, -0.2}},
                 {{2.4, -0.2}, {2.0, -0.2}}, {{-1.0, -1.0}, {3.0, -1.0}}, {{-1.0, 1.0}, {3.0, 1.0}}};
  LocalPlanner lp;
  const Pose2 goal{1.8, 0.0, 0.0};
  lp.set_path(straight_path({0.0, 0.3}, {1.3, 0.3}, 0.0));
  const RunResult r = run(world, lp, {0.0, 0.3, 0.0}, goal, 40.0);
  REQUIRE(r.status == LocalStatus::arrived);
  CHECK(norm(position(r.pose) - position(goal)) <= 0.03);
  CHECK(std::fabs(wrap_angle(r.pose.theta - goal.theta)) <= 2.0 * kPi / 180.0);
  CHECK(r.min_clearance >= 0.05);
}

TEST_CASE("the goal behind, a wall too close to turn either way: it steps away, turns and arrives",
          "[control][final]") {
  // A wall along the robot's left side, 6 cm off: turning either way swings a left corner to within
  // 4 cm of it. The goal is 0.45 m behind (and 0.1 m further from the wall), facing back.
  KinematicWorld world;
  world.walls = {{{-1.5, 0.26}, {1.5, 0.26}}};
  LocalPlanner lp;
  const Pose2 goal{-0.45, -0.1, kPi};
  const RunResult r = run(world, lp, {0.0, 0.0, 0.0}, goal, 30.0);
  REQUIRE(r.status == LocalStatus::arrived);
  CHECK(norm(position(r.pose) - position(goal)) <= 0.03);
  CHECK(r.min_clearance >= 0.05);
}

TEST_CASE("points inside the body (stale memory, a person walked through) neither block nor hold it",
          "[control][follow]") {
  // A clear corridor ahead, and a line of remembered points running through the body and out past
  // its rear-left corner (hospital_crowd seed 8 stood on such a line in L3's doorway).
  KinematicWorld world;
  world.walls = {{{-1.0, -0.75}, {6.0, -0.75}}, {{-1.0, 0.75}, {6.0, 0.75}}};
  LocalPlanner lp;
  lp.set_path(straight_path({0.0, 0.0}, {3.0, 0.0}, 0.0));
  static Vec2 pts[1100];
  Pose2 pose{0.0, 0.0, 0.0};
  Twist vel;
  double travelled = 0.0;
  for (int k = 0; k < 40; ++k) {  // 2 s
    uint32_t n = world.scan(pose, pts, 1024);
    // The line is fixed in the map; in the robot frame it moves back as the robot moves on.
    for (int i = 0; i < 8; ++i) pts[n++] = transform(inverse(pose), Vec2{-0.02 - 0.025 * i, 0.02 + 0.01 * i});
    LocalInput in;
    in.pose = pose;
    in.velocity = vel;
    in.goal = {3.0, 0.0, 0.0};
    in.points = pts;
    in.point_count = n;
    in.dt = 0.05;
    const LocalOutput out = lp.step(in);
    vel = out.cmd;
    const Pose2 next = advance(pose, vel, 0.05);
    travelled += norm(position(next) - position(pose));
    pose = next;
  }
  CHECK(travelled > 0.3);
}

TEST_CASE("a dynamic object within 0.8 m caps the speed at 0.3 m/s", "[control][dynamic]") {
  KinematicWorld world;
  world.walls = {{{-1.0, -1.5}, {8.0, -1.5}}, {{-1.0, 1.5}, {8.0, 1.5}}};
  LocalPlanner lp;
  lp.set_path(straight_path({0.0, 0.0}, {7.0, 0.0}, 0.0));
  // A person walking towards the robot along y = 0.8 (passing beside it).
  msgs::Obstacles obs;
  obs.count = 1;
  obs.items[0].length = obs.items[0].width = 0.4;
  obs.items[0].vx = -0.4;
  obs.items[0].dynamic = true;
  Pose2 pose{0.0, 0.0, 0.0};
  Twist vel;
  static Vec2 pts[1024];
  int near_cycles = 0;
  double max_near = 0.0, max_far = 0.0, min_gap = 1e9;
  for (double t = 0.0; t < 12.0; t += 0.05) {
    obs.items[0].x = 6.0 - 0.4 * t;
    obs.items[0].y = 0.8;
    LocalInput in;
    in.pose = pose;
    in.velocity = vel;
    in.goal = {7.0, 0.0, 0.0};
    in.point_count = world.scan(pose, pts, 1024);
    in.points = pts;
    in.obstacles = &obs;
    in.dt = 0.05;
    const LocalOutput out = lp.step(in);
    vel = out.cmd;
    if (out.nearest_dynamic <= 0.8) {
      ++near_cycles;
      max_near = std::max(max_near, speed(vel));
    } else {
      max_far = std::max(max_far, speed(vel));
    }
    min_gap = std::min(min_gap, out.nearest_dynamic);
    pose = advance(pose, vel, 0.05);
  }
  CHECK(near_cycles > 10);
  CHECK(max_near <= 0.3 + 1e-9);
  CHECK(max_far > 0.45);
  // It keeps its distance: the body stays clear of the person's edge by more than the bare minimum.
  CHECK(min_gap > 0.2);
}

namespace {

// A person (a disc, as the simulator's people) walking a straight line through a 1.5 m corridor
// along the robot's path, never avoiding the robot; the planner gets its laser returns and its track.
struct CorridorPerson {
  Vec2 start;
  Vec2 velocity;
  double radius = 0.2;
};

struct PersonRun {
  double min_gap = 1e9;  // footprint to the person's edge (m)
  double min_wall = 1e9;
  double end_x = 0.0;
  double max_lateral = 0.0;
};

PersonRun corridor_with_person(const LocalPlannerConfig& config, const CorridorPerson& person, double t_max) {
  const std::vector<Segment> walls = {{{-3.0, -0.75}, {12.0, -0.75}}, {{-3.0, 0.75}, {12.0, 0.75}}};
  KinematicWorld world;
  LocalPlanner lp(config);
  lp.set_path(straight_path({0.0, 0.0}, {10.0, 0.0}, 0.0));
  msgs::Obstacles obs;
  obs.count = 1;
  obs.items[0].length = obs.items[0].width = 2.0 * person.radius;
  obs.items[0].vx = person.velocity.x;
  obs.items[0].vy = person.velocity.y;
  obs.items[0].dynamic = true;
  Pose2 pose{0.0, 0.0, 0.0};
  Twist vel;
  static Vec2 pts[1024];
  PersonRun r;
  const double dt = 0.05;
  for (double t = 0.0; t < t_max; t += dt) {
    const Vec2 p = person.start + t * person.velocity;
    // The laser sees the person as a 12-sided polygon round its disc.
    world.walls = walls;
    for (int k = 0; k < 12; ++k) {
      const double a0 = k * kPi / 6.0, a1 = (k + 1) * kPi / 6.0;
      world.walls.push_back(
          {p + person.radius * Vec2{std::cos(a0), std::sin(a0)}, p + person.radius * Vec2{std::cos(a1), std::sin(a1)}});
    }
    obs.items[0].x = p.x;
    obs.items[0].y = p.y;
    LocalInput in;
    in.pose = pose;
    in.velocity = vel;
    in.goal = {10.0, 0.0, 0.0};
    in.point_count = world.scan(pose, pts, 1024);
    in.points = pts;
    in.obstacles = &obs;
    in.dt = dt;
    vel = lp.step(in).cmd;
    pose = advance(pose, vel, dt);
    const Vec2 p_next = person.start + (t + dt) * person.velocity;
    r.min_gap =
        std::min(r.min_gap, distance_to_footprint(config.footprint, transform(inverse(pose), p_next)) - person.radius);
    world.walls = walls;
    r.min_wall = std::min(r.min_wall, world.clearance(pose));
    r.max_lateral = std::max(r.max_lateral, std::fabs(pose.y));
  }
  r.end_x = pose.x;
  return r;
}

}  // namespace

TEST_CASE("a person walking head-on down a 1.5 m corridor: the robot steps aside, no contact", "[control][dynamic]") {
  // Walking 0.5 m/s straight down the robot's path from 5 m ahead; the robot has to leave the line.
  const CorridorPerson person{{5.0, 0.0}, {-0.5, 0.0}};
  const PersonRun r = corridor_with_person(LocalPlannerConfig{}, person, 24.0);
  INFO("min gap " << r.min_gap << " m, wall clearance " << r.min_wall << " m, lateral " << r.max_lateral << " m, end x "
                  << r.end_x);
  CHECK(r.min_gap > 0.05);
  CHECK(r.min_wall >= 0.05);
  CHECK(r.max_lateral > 0.2);  // it stepped aside ...
  CHECK(r.end_x > 8.0);        // ... and went on
  // Without the prediction the same run ends in contact: the situation is a real test.
  LocalPlannerConfig blind_to_motion;
  blind_to_motion.w_dynamic = 0.0;
  CHECK(corridor_with_person(blind_to_motion, person, 24.0).min_gap < 0.05);
}

TEST_CASE("a person overtaking from behind faster than the robot may drive: it makes room", "[control][dynamic]") {
  // 0.5 m/s from 1.2 m behind on the path line; near it the robot is capped at 0.3 m/s and the
  // laser does not see behind: the track (kept by the tracker's watch) is all it has.
  const CorridorPerson person{{-1.2, 0.0}, {0.5, 0.0}};
  const PersonRun r = corridor_with_person(LocalPlannerConfig{}, person, 24.0);
  INFO("min gap " << r.min_gap << " m, wall clearance " << r.min_wall << " m, lateral " << r.max_lateral << " m, end x "
                  << r.end_x);
  CHECK(r.min_gap > 0.05);
  CHECK(r.min_wall >= 0.05);
  CHECK(r.end_x > 8.0);
  LocalPlannerConfig blind_to_motion;
  blind_to_motion.w_dynamic = 0.0;
  CHECK(corridor_with_person(blind_to_motion, person, 24.0).min_gap < 0.05);
}
