// A tiny kinematic world for the safety monitor tests: straight walls, a holonomic robot that obeys the
// monitor's command instantly (like the course simulator), a ray-cast 1000-beam laser and odometry at
// 30 Hz, requests, obstacles and heartbeats at 100 Hz, on a 1 ms clock. Faults are switched on by flags.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/geometry.hpp"
#include "core/robot.hpp"
#include "msgs/all.hpp"
#include "safety/footprint_sweep.hpp"
#include "safety/safety_monitor.hpp"

namespace pp::safety::test {

constexpr int64_t kMs = 1000000;

inline bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Exact distance between the footprint at pose and a wall segment (0 when they touch or overlap).
inline double footprint_to_segment(const Footprint& fp, const Pose2& pose, const Segment& wall) {
  const Pose2 inv = inverse(pose);
  const Segment s{transform(inv, wall.a), transform(inv, wall.b)};
  const Vec2 corners[4] = {{fp.x_min, fp.y_min}, {fp.x_max, fp.y_min}, {fp.x_max, fp.y_max}, {fp.x_min, fp.y_max}};
  if (signed_distance(fp, s.a) <= 0.0 || signed_distance(fp, s.b) <= 0.0) return 0.0;
  double best = std::min(signed_distance(fp, s.a), signed_distance(fp, s.b));
  for (int i = 0; i < 4; ++i) {
    if (segments_cross(corners[i], corners[(i + 1) % 4], s.a, s.b)) return 0.0;
    best = std::min(best, distance(corners[i], s));
  }
  return best;
}

struct World {
  SafetyParams params;
  SafetyMonitor monitor;
  std::vector<Segment> walls;
  Pose2 pose;           // true pose = odometry pose (perfect odometry unless a fault says otherwise)
  Twist velocity;       // what the base does: the monitor's last command
  Twist request;        // what the "controller" asks for
  int64_t now = 0;      // ns
  double noise = 0.01;  // uniform +- laser noise (m), as in the course simulator
  uint32_t rng = 12345;

  // Fault switches.
  bool send_scans = true;
  bool send_odometry = true;
  bool send_requests = true;
  bool send_obstacles = true;
  bool send_control_heartbeat = true;
  bool control_stalled = false;  // heartbeats keep coming (from a health publisher) but cycles stop
  uint64_t control_cycles = 0;
  bool freeze_scan = false;       // repeat the last scan under new stamps
  double nan_fraction = 0.0;      // fraction of beams turned to NaN
  uint64_t control_misses = 0;    // reported deadline misses of "control"
  Pose2 odometry_offset;          // added to each reported odometry component (jump injection)
  bool obstacle_present = false;  // one obstacle reported at obstacle_distance
  bool obstacle_dynamic = true;
  double obstacle_distance = 0.5;

  // Record.
  double min_clearance = std::numeric_limits<double>::infinity();
  double max_speed_seen = 0.0;
  double max_turn_seen = 0.0;
  double max_decel = 0.0;  // m/s^2, largest speed drop between two monitor steps over their time apart
  int64_t last_step_ns = -1;
  msgs::SafetyStatus status;
  msgs::BaseCommand command;
  msgs::LaserScan scan;
  uint64_t seq = 0;
  int64_t scan_period = 1000000000LL / 30;
  int64_t odometry_period = 1000000000LL / 30;
  int64_t next_scan = 0;
  int64_t next_odometry = 0;

  explicit World(const SafetyParams& p = SafetyParams{}) : params(p), monitor(p) {}

  double uniform() {  // [-1, 1)
    rng = rng * 1664525u + 1013904223u;
    return (rng >> 8) * (2.0 / 16777216.0) - 1.0;
  }

  double true_clearance() const {
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& w : walls) best = std::min(best, footprint_to_segment(params.footprint, pose, w));
    return best;
  }

  void make_scan() {
    if (freeze_scan && scan.count > 0) {
      scan.header.stamp_ns = now;
      scan.header.seq = ++seq;
      return;
    }
    scan = msgs::LaserScan{};
    scan.header.stamp_ns = now;
    scan.header.seq = ++seq;
    msgs::set_pico_geometry(scan);
    const int nan_beams = static_cast<int>(nan_fraction * scan.count);
    for (uint32_t i = 0; i < scan.count; ++i) {
      const double a = pose.theta + scan.angle_min + i * scan.angle_increment;
      const Vec2 o{pose.x, pose.y}, d{std::cos(a), std::sin(a)};
      double best = std::numeric_limits<double>::infinity();
      for (const Segment& w : walls) {
        const Vec2 e = w.b - w.a;
        const double den = cross(d, e);
        if (std::fabs(den) < 1e-12) continue;
        const double t = cross(w.a - o, e) / den;  // along the ray
        const double u = cross(w.a - o, d) / den;  // along the wall
        if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
      }
      float r = 0.0f;  // no return comes back near 0, like the course simulator
      if (best <= robot::kLaserRangeMax) r = static_cast<float>(best + noise * uniform());
      if (static_cast<int>(i) < nan_beams) r = std::numeric_limits<float>::quiet_NaN();
      scan.ranges[i] = r;
    }
  }

  void send_scan() {
    if (!send_scans) return;
    make_scan();
    monitor.on_scan(scan);
  }

  void send_odometry_sample() {
    if (!send_odometry) return;
    msgs::Odometry o;
    o.header.stamp_ns = now;
    o.header.seq = ++seq;
    o.x = pose.x + odometry_offset.x;
    o.y = pose.y + odometry_offset.y;
    o.theta = wrap_angle(pose.theta + odometry_offset.theta);
    monitor.on_odometry(o);
  }

  void send_sensors() {
    send_scan();
    send_odometry_sample();
  }

  void send_control() {
    if (send_requests) {
      msgs::BaseCommand r;
      r.header.stamp_ns = now;
      r.header.seq = ++seq;
      r.vx = request.vx;
      r.vy = request.vy;
      r.w = request.w;
      r.source = msgs::CommandSource::control;
      monitor.on_request(r);
    }
    if (send_obstacles) {
      msgs::Obstacles obs;
      obs.header.stamp_ns = now;
      if (obstacle_present) {
        obs.count = 1;
        obs.items[0].dynamic = obstacle_dynamic;
        obs.items[0].distance = obstacle_distance;
      }
      monitor.on_obstacles(obs);
    }
    msgs::ThreadHealth h;
    h.header.stamp_ns = now;
    if (send_control_heartbeat) {
      msgs::copy_text(h.name, "control");
      if (!control_stalled) ++control_cycles;
      h.cycles = control_cycles;
      h.deadline_misses = control_misses;
      monitor.on_health(h);
    }
    msgs::copy_text(h.name, "localization");
    h.cycles = static_cast<uint64_t>(now / kMs);
    h.deadline_misses = 0;
    monitor.on_health(h);
  }

  void step_monitor() {
    const double before = speed();
    command = monitor.step(now, status);
    velocity = {command.vx, command.vy, command.w};
    if (last_step_ns >= 0 && now > last_step_ns) {
      max_decel = std::max(max_decel, (before - speed()) / ((now - last_step_ns) * 1e-9));
    }
    last_step_ns = now;
    max_speed_seen = std::max(max_speed_seen, std::hypot(velocity.vx, velocity.vy));
    max_turn_seen = std::max(max_turn_seen, std::fabs(velocity.w));
  }

  // Runs for `seconds`: laser and odometry at their periods (each scan also wakes the monitor), the 100 Hz
  // cycle, 1 ms motion steps.
  void run(double seconds) {
    const int64_t end = now + static_cast<int64_t>(std::llround(seconds * 1e9));
    while (now < end) {
      bool woke = false;
      if (now >= next_odometry) {
        send_odometry_sample();
        next_odometry += odometry_period;
        if (next_odometry <= now) next_odometry = now + odometry_period;
      }
      if (now >= next_scan) {
        send_scan();
        next_scan += scan_period;
        if (next_scan <= now) next_scan = now + scan_period;
        woke = send_scans;
      }
      if (now % (10 * kMs) == 0) {
        send_control();
        woke = true;
      }
      if (woke) step_monitor();
      pose = compose(pose, pose_after(velocity, 1e-3));
      now += kMs;
      min_clearance = std::min(min_clearance, true_clearance());
    }
  }

  // One exact 10 ms cycle with every input fresh (sensors at 100 Hz here), for exact per-cycle values.
  void cycle() {
    now += 10 * kMs;
    send_sensors();
    send_control();
    step_monitor();
    pose = compose(pose, pose_after(velocity, 0.01));
    min_clearance = std::min(min_clearance, true_clearance());
  }

  double speed() const { return std::hypot(velocity.vx, velocity.vy); }
};

// Walls of a closed rectangular room [x0, x1] x [y0, y1].
inline std::vector<Segment> room(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
}

}  // namespace pp::safety::test
