// The safety monitor's cycle with full 1000-beam scans: step() alone, and on_scan() + step(), the
// reaction from a scan's arrival to the gated command (which includes remember(), the blind side's
// memory taking the scan, also timed alone). A new scan every cycle (the worst case).
// The robot stays at the origin (the scans do not follow its output): each step sees the same scene.
#include <algorithm>
#include <chrono>

#include "bench/module_cycles.hpp"
#include "bench/synthetic_scans.hpp"
#include "bench/thread_cpu.hpp"
#include "msgs/all.hpp"
#include "safety/safety_monitor.hpp"

namespace pp::bench {

namespace {

using Clock = std::chrono::steady_clock;

struct Scene {
  const char* key;
  const char* name;
  std::vector<Segment> walls;
  safety::Twist request;
};

void run_scene(const Scene& sc, std::size_t iterations, Section& out) {
  safety::SafetyMonitor monitor{safety::SafetyParams{}};
  const auto scans = cast_scans(sc.walls, 64);
  std::vector<double> step_us, reaction_us, remember_us;
  step_us.reserve(iterations);
  reaction_us.reserve(iterations);
  remember_us.reserve(iterations);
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
  const std::size_t warmup = 200;  // and the initial hold while the inputs become fresh
  for (std::size_t i = 0; i < iterations + warmup; ++i) {
    const int64_t now = static_cast<int64_t>(i + 1) * 10'000'000LL;  // 100 Hz
    scan = scans[i % scans.size()];
    scan.header = {now, ++seq};
    odom.header = {now, ++seq};
    request.header = {now, ++seq};
    obstacles.header = {now, ++seq};
    control.header = {now, ++seq};
    localization.header = {now, ++seq};
    ++control.cycles;  // alive: the cycle counts move on
    ++localization.cycles;
    rest_if_due();
    monitor.on_odometry(odom);
    monitor.on_request(request);
    monitor.on_obstacles(obstacles);
    monitor.on_health(control);
    monitor.on_health(localization);
    const auto t0 = Clock::now();
    monitor.on_scan(scan);
    const auto t1 = Clock::now();
    monitor.remember();  // what step() does first, timed alone
    const auto t2 = Clock::now();
    const msgs::BaseCommand cmd = monitor.step(now, status);
    const auto t3 = Clock::now();
    checksum += cmd.vx + cmd.w;
    if (i < warmup) continue;
    step_us.push_back(std::chrono::duration<double, std::micro>(t3 - t2).count());
    reaction_us.push_back(std::chrono::duration<double, std::micro>(t3 - t0).count());
    remember_us.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
  }
  const std::string key = sc.key;
  out.series.push_back(make_series(key + "_step", std::string("safety step(), ") + sc.name, std::move(step_us)));
  out.series.push_back(
      make_series(key + "_reaction", std::string("safety scan -> command, ") + sc.name, std::move(reaction_us)));
  out.series.push_back(make_series(
      key + "_remember", std::string("safety remember() (part of the reaction), ") + sc.name, std::move(remember_us)));
  out.info[key] = {{"state", static_cast<int>(status.state)},
                   {"reason", static_cast<int>(status.reason)},
                   {"scale", status.scale},
                   {"min_clearance_m", status.min_clearance},
                   {"checksum", checksum}};
}

}  // namespace

Section run_safety_cycle(const ModuleOptions& o) {
  Section s;
  s.name = "safety";
  s.title = "safety cycle: SafetyMonitor with a new 1000-beam scan every step (in process, no bus)";
  std::vector<Segment> corridor = {
      {{-5.0, 0.26}, {5.0, 0.26}}, {{-5.0, -0.26}, {5.0, -0.26}}, {{0.5, -0.26}, {0.5, 0.26}}};
  std::vector<Segment> post = room(-4.0, -4.0, 4.0, 4.0);
  post.push_back({{0.13, 0.10}, {0.13, 0.20}});
  const Scene scenes[] = {
      {"open_room", "open room, 0.5 m/s", room(-4.0, -4.0, 4.0, 4.0), {0.5, 0.0, 0.0}},
      {"corridor", "6 cm corridor, 0.5 m/s + 1.2 rad/s", corridor, {0.5, 0.0, 1.2}},
      {"wall_ahead", "wall 0.3 m ahead, 0.5 m/s", room(-4.0, -4.0, 0.4, 4.0), {0.5, 0.0, 0.0}},
      {"blocked_curve", "curve blocked by a post (fallbacks)", post, {0.2, 0.0, 0.5}},
  };
  const std::size_t iterations = std::max<std::size_t>(o.samples, 10) * 10;  // cheap: 10x the samples
  for (const Scene& sc : scenes) run_scene(sc, iterations, s);
  s.info["iterations"] = iterations;
  return s;
}

}  // namespace pp::bench
