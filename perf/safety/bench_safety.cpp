// Benchmark of the safety monitor's cycle with full 1000-beam scans: the time of one step(), and the
// reaction from a scan's arrival (on_scan) to the gated command (step) returned. Reports percentiles in
// microseconds; never fails. Scenarios go from open space to the worst case (many points within reach of
// a fast curved sweep, blocked, so the fallbacks are swept as well).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "core/robot.hpp"
#include "msgs/all.hpp"
#include "safety/safety_monitor.hpp"

using namespace pp;
using namespace pp::safety;

namespace {

using Clock = std::chrono::steady_clock;

struct Scenario {
  const char* name;
  std::vector<Segment> walls;
  Twist request;
};

std::vector<Segment> room(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
}

// Ray-cast scans of the walls from the origin with +-1 cm noise; each one different so none is "frozen".
std::vector<msgs::LaserScan> make_scans(const std::vector<Segment>& walls, int n) {
  std::vector<msgs::LaserScan> scans(n);
  uint32_t rng = 1;
  for (auto& s : scans) {
    s.angle_min = robot::kLaserAngleMin;
    s.angle_increment = robot::kLaserAngleIncrement;
    s.range_min = static_cast<float>(robot::kLaserRangeMin);
    s.range_max = static_cast<float>(robot::kLaserRangeMax);
    s.count = robot::kLaserBeams;
    for (uint32_t i = 0; i < s.count; ++i) {
      const double a = s.angle_min + i * s.angle_increment;
      const Vec2 d{std::cos(a), std::sin(a)};
      double best = 1e9;
      for (const Segment& w : walls) {
        const Vec2 e = w.b - w.a;
        const double den = cross(d, e);
        if (std::fabs(den) < 1e-12) continue;
        const double t = cross(w.a, e) / den;  // along the ray
        const double u = cross(w.a, d) / den;  // along the wall
        if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
      }
      rng = rng * 1664525u + 1013904223u;
      const double noise = 0.01 * ((rng >> 8) * (2.0 / 16777216.0) - 1.0);
      s.ranges[i] = best <= robot::kLaserRangeMax ? static_cast<float>(best + noise) : 0.0f;
    }
  }
  return scans;
}

double percentile(std::vector<double>& v, double p) {
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void report(const char* scenario, const char* what, std::vector<double> us) {
  const double p50 = percentile(us, 0.50), p99 = percentile(us, 0.99), p999 = percentile(us, 0.999);
  const double mx = *std::max_element(us.begin(), us.end());
  std::printf("%-34s %-22s p50 %7.2f  p99 %7.2f  p99.9 %7.2f  max %8.2f us  (n=%zu)\n", scenario, what, p50, p99,
              p999, mx, us.size());
}

void run(const Scenario& sc, int iterations) {
  SafetyMonitor monitor{SafetyParams{}};
  const auto scans = make_scans(sc.walls, 64);
  std::vector<double> step_us, reaction_us;
  step_us.reserve(iterations);
  reaction_us.reserve(iterations);
  msgs::SafetyStatus status;
  msgs::Odometry odom;
  msgs::BaseCommand request;
  request.vx = sc.request.vx;
  request.vy = sc.request.vy;
  request.w = sc.request.w;
  msgs::Obstacles obstacles;
  msgs::ThreadHealth control, localization;
  msgs::copy_text(control.name, "control");
  msgs::copy_text(localization.name, "localization");
  msgs::LaserScan scan;
  uint64_t seq = 0;
  double checksum = 0.0;
  for (int i = 0; i < iterations + 200; ++i) {
    const int64_t now = (i + 1) * 10'000'000LL;  // 100 Hz, every cycle a new scan (the worst case)
    scan = scans[static_cast<std::size_t>(i) % scans.size()];
    scan.header = {now, ++seq};
    odom.header = {now, ++seq};
    request.header = {now, ++seq};
    obstacles.header = {now, ++seq};
    control.header = {now, ++seq};
    localization.header = {now, ++seq};
    ++control.cycles;  // alive: the cycle counts move on
    ++localization.cycles;
    monitor.on_odometry(odom);
    monitor.on_request(request);
    monitor.on_obstacles(obstacles);
    monitor.on_health(control);
    monitor.on_health(localization);
    const auto t0 = Clock::now();
    monitor.on_scan(scan);
    const auto t1 = Clock::now();
    const msgs::BaseCommand out = monitor.step(now, status);
    const auto t2 = Clock::now();
    checksum += out.vx + out.w;
    if (i < 200) continue;  // warm-up (and the initial hold while the inputs become fresh)
    step_us.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
    reaction_us.push_back(std::chrono::duration<double, std::micro>(t2 - t0).count());
  }
  report(sc.name, "step()", step_us);
  report(sc.name, "scan -> command", reaction_us);
  std::printf("%-34s state %d reason %d scale %.3f clearance %.3f (checksum %.3f)\n", "", static_cast<int>(status.state),
              static_cast<int>(status.reason), status.scale, status.min_clearance, checksum);
}

}  // namespace

int main(int argc, char** argv) {
  const int iterations = argc > 1 ? std::max(1000, std::atoi(argv[1])) : 20000;
  // The robot stays at the origin (the scans do not change with its output): each step sees the same scene.
  std::vector<Segment> corridor = {{{-5.0, 0.26}, {5.0, 0.26}}, {{-5.0, -0.26}, {5.0, -0.26}},
                                   {{0.5, -0.26}, {0.5, 0.26}}};
  std::vector<Segment> post = room(-4.0, -4.0, 4.0, 4.0);
  post.push_back({{0.13, 0.10}, {0.13, 0.20}});
  const Scenario scenarios[] = {
      {"open room, 0.5 m/s", room(-4.0, -4.0, 4.0, 4.0), {0.5, 0.0, 0.0}},
      {"corridor 6 cm, 0.5 m/s + 1.2 rad/s", corridor, {0.5, 0.0, 1.2}},
      {"wall 0.3 m ahead, 0.5 m/s", room(-4.0, -4.0, 0.4, 4.0), {0.5, 0.0, 0.0}},
      {"blocked curve by a post (fallback)", post, {0.2, 0.0, 0.5}},
  };
  std::printf("picopilot_bench_safety: %d steps per scenario, 1000-beam scans, new scan every step\n", iterations);
  for (const Scenario& sc : scenarios) run(sc, iterations);
  return 0;
}
