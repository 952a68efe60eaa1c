// Test-only synthetic world; see sim_fixture.hpp.
#include "sim_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/robot.hpp"

namespace pp::loctest {

namespace {
map::Polygon box(double x0, double y0, double x1, double y1) {
  map::Polygon p;
  p.sides = {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
  return p;
}
}  // namespace

map::Map make_test_map() {
  map::Map m;
  m.source = "test_l_room";
  // L-shaped room 6 x 8 m, main part x [0, 6] y [0, 5], upper arm x [0, 3.5] y [5, 8].
  m.walls = {
      {{0, 0}, {6, 0}},
      {{6, 0}, {6, 1.0}},
      {{6, 1.8}, {6, 5}},
      {{6, 5}, {3.5, 5}},
      {{3.5, 5}, {3.5, 8}},
      {{3.5, 8}, {0, 8}},
      {{0, 8}, {0, 0}},
      // Closet behind the door, x [6, 7.2] y [1.0, 2.6].
      {{6, 1.0}, {7.2, 1.0}},
      {{7.2, 1.0}, {7.2, 2.6}},
      {{7.2, 2.6}, {6, 2.6}},
      // A short partition sticking out of the right wall: breaks the room's symmetry further.
      {{6, 3.6}, {5.2, 3.6}},
  };
  map::Cabinet c0;
  c0.index = 0;
  c0.shape = box(0.0, 4.5, 0.5, 5.3);
  // Front first: the side facing +x.
  c0.shape.sides = {
      {{0.5, 4.5}, {0.5, 5.3}}, {{0.5, 5.3}, {0.0, 5.3}}, {{0.0, 5.3}, {0.0, 4.5}}, {{0.0, 4.5}, {0.5, 4.5}}};
  map::Cabinet c1;
  c1.index = 1;
  c1.shape = box(2.0, 7.5, 2.8, 8.0);
  m.cabinets = {c0, c1};
  m.doors = {box(5.97, 1.0, 6.03, 1.8)};
  m.start_area = box(0.8, 0.8, 1.8, 1.8);
  m.bounds = {0.0, 0.0, 7.2, 8.0};
  return m;
}

World world_from_map(const map::Map& m, bool door_closed) {
  World w;
  w.solid = map::static_segments(m);  // walls and cabinets; a grid map's outline
  if (door_closed)
    for (const auto& d : m.doors) w.solid.insert(w.solid.end(), d.sides.begin(), d.sides.end());
  return w;
}

World world_from_map(const map::Map& m, const std::vector<bool>& door_closed) {
  World w = world_from_map(m, false);
  for (size_t i = 0; i < m.doors.size() && i < door_closed.size(); ++i)
    if (door_closed[i]) w.solid.insert(w.solid.end(), m.doors[i].sides.begin(), m.doors[i].sides.end());
  return w;
}

void add_box(World& w, double x0, double y0, double x1, double y1) {
  const map::Polygon p = box(x0, y0, x1, y1);
  w.solid.insert(w.solid.end(), p.sides.begin(), p.sides.end());
}

void cast_scan(const World& world, const Pose2& pose, double noise, localization::Rng& rng, msgs::LaserScan& scan) {
  msgs::set_pico_geometry(scan);
  ++scan.header.seq;
  for (int i = 0; i < robot::kLaserBeams; ++i) {
    const double a = pose.theta + robot::kLaserAngleMin + i * robot::kLaserAngleIncrement;
    const Vec2 u{std::cos(a), std::sin(a)};
    const Vec2 o = position(pose);
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : world.solid) {
      const Vec2 e = s.b - s.a;
      const double den = cross(u, e);
      if (std::fabs(den) < 1e-12) continue;
      const Vec2 w = s.a - o;
      const double t = cross(w, e) / den;  // along the ray
      const double v = cross(w, u) / den;  // along the segment
      if (t > 0.0 && v >= 0.0 && v <= 1.0) best = std::min(best, t);
    }
    const double n = rng.normal(noise);
    scan.ranges[i] = best <= robot::kLaserRangeMax ? static_cast<float>(best + n) : 0.0f;
  }
}

Drive::Drive(const World& world, Pose2 start, double dx, double dy, double dw, uint64_t seed)
    : world_(world), truth_(start), drift_x_(dx), drift_y_(dy), drift_w_(dw), rng_(seed) {}

Sample Drive::step(localization::Localizer& loc, const Twist& tw) {
  const double dt = 1.0 / 30.0;
  truth_ = compose(truth_, {tw.vx * dt, tw.vy * dt, tw.w * dt});
  odom_ = compose(odom_, {tw.vx * (1 + drift_x_) * dt, tw.vy * (1 + drift_y_) * dt, tw.w * (1 + drift_w_) * dt});
  msgs::Odometry od;
  od.header.seq = static_cast<uint64_t>(steps_) + 1;
  od.x = odom_.x;
  od.y = odom_.y;
  od.theta = odom_.theta;
  od.vx = tw.vx;
  od.vy = tw.vy;
  od.w = tw.w;
  loc.on_odometry(od);
  cast_scan(world_, truth_, 0.01, rng_, scan_);
  loc.on_scan(scan_);
  Sample s;
  s.step = steps_++;
  s.truth = truth_;
  s.estimate = loc.estimate();
  s.error_xy = std::hypot(s.estimate.pose.x - truth_.x, s.estimate.pose.y - truth_.y);
  s.error_theta = std::fabs(wrap_angle(s.estimate.pose.theta - truth_.theta));
  s.clearance = std::numeric_limits<double>::infinity();
  for (const Segment& seg : world_.solid) s.clearance = std::min(s.clearance, distance(position(truth_), seg));
  return s;
}

Twist go_to(const Pose2& truth, Vec2 target, double vmax) {
  const Vec2 d = target - position(truth);
  const double dist = norm(d);
  Twist t;
  if (dist < 1e-6) return t;
  const double speed = std::min(vmax, 1.0 * dist);
  const Vec2 v = rotate((speed / dist) * d, -truth.theta);
  t.vx = v.x;
  t.vy = v.y;
  const double heading = std::atan2(d.y, d.x);
  t.w = std::clamp(1.5 * wrap_angle(heading - truth.theta), -0.8, 0.8);
  return t;
}

Errors errors(const std::vector<Sample>& samples, size_t from) {
  Errors e;
  double sx = 0.0, st = 0.0;
  for (size_t i = from; i < samples.size(); ++i) {
    sx += samples[i].error_xy * samples[i].error_xy;
    st += samples[i].error_theta * samples[i].error_theta;
    e.max_xy = std::max(e.max_xy, samples[i].error_xy);
    ++e.count;
  }
  if (e.count > 0) {
    e.rmse_xy = std::sqrt(sx / e.count);
    e.rmse_theta = std::sqrt(st / e.count);
  }
  return e;
}

}  // namespace pp::loctest
