// Times cross-map plans on the hospital map at 5 cm resolution (start area <-> every cabinet, and
// cabinet <-> cabinet), plus one costmap update and one laser marking pass. Reports, never fails.
// Usage: picopilot_bench_planning [map.json] [repetitions]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "map/map.hpp"
#include "planning/costmap.hpp"
#include "planning/global_planner.hpp"

using namespace pp;
using namespace pp::planning;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Thread CPU time: on a shared machine the wall-clock tail is mostly preemption; CPU time is the work.
double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

void report(const char* what, std::vector<double> v) {
  std::sort(v.begin(), v.end());
  auto pct = [&](double p) { return v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))]; };
  std::printf("%-34s n=%-6zu p50 %.3f ms  p99 %.3f ms  max %.3f ms\n", what, v.size(), pct(0.5), pct(0.99), v.back());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json";
  const int reps = argc > 2 ? std::atoi(argv[2]) : 20;
  auto loaded = map::load_map(path);
  if (!loaded) {
    std::fprintf(stderr, "bench_planning: %s\n", loaded.error().c_str());
    return 1;
  }
  const map::Map& m = *loaded;
  const auto t_build = Clock::now();
  Costmap cm(map::rasterize(m, 0.05, 0.5, false));
  for (int d = 0; d < static_cast<int>(m.doors.size()); ++d) cm.add_door(map::door_segments(m, d));
  cm.update(0.0);
  const double build_ms = ms_since(t_build);
  std::printf("map %s: %d x %d cells at 5 cm (%.1f x %.1f m), %zu doors, %zu cabinets; costmap built in %.1f ms\n",
              path.c_str(), cm.cols(), cm.rows(), cm.cols() * 0.05, cm.rows() * 0.05, m.doors.size(),
              m.cabinets.size(), build_ms);

  std::vector<Pose2> places;
  if (m.start_area) {
    Vec2 c;
    for (const Segment& s : m.start_area->sides) c = c + s.a;
    c = (1.0 / m.start_area->sides.size()) * c;
    places.push_back({c.x, c.y, 0.0});
  }
  for (const map::Cabinet& c : m.cabinets) places.push_back(c.target);

  GlobalPlanner planner(cm.spec());
  msgs::Path out;
  std::vector<double> all, longest, all_cpu, longest_cpu;
  double max_len = 0.0;
  int statuses[5] = {0, 0, 0, 0, 0};
  for (size_t a = 0; a < places.size(); ++a) {
    for (size_t b = 0; b < places.size(); ++b) {
      if (a == b) continue;
      PlanResult r;
      std::vector<double> times, cpu;
      for (int k = 0; k < reps; ++k) {
        const double c0 = cpu_ms();
        const auto t0 = Clock::now();
        r = planner.plan(cm, places[a], places[b], out);
        times.push_back(ms_since(t0));
        cpu.push_back(cpu_ms() - c0);
      }
      ++statuses[static_cast<int>(r.status)];
      all.insert(all.end(), times.begin(), times.end());
      all_cpu.insert(all_cpu.end(), cpu.begin(), cpu.end());
      if (r.length > max_len) {
        max_len = r.length;
        longest = times;
        longest_cpu = cpu;
      }
    }
  }
  std::printf("plans: ok %d, approach %d, no_route %d, goal_blocked %d, invalid %d; longest path %.2f m\n",
              statuses[0], statuses[1], statuses[2], statuses[3], statuses[4], max_len);
  report("plan, all place pairs (wall)", all);
  report("plan, all place pairs (cpu)", all_cpu);
  report("plan, longest pair (wall)", longest);
  report("plan, longest pair (cpu)", longest_cpu);

  // Worst case for A*: every door closed, so a search for an unreachable goal exhausts its region.
  {
    Costmap closed = cm;
    for (int d = 0; d < closed.door_count(); ++d) closed.set_door_closed(d, true);
    closed.update(0.0);
    std::vector<double> times, cpu;
    for (size_t b = 1; b < places.size(); ++b) {
      for (int k = 0; k < reps; ++k) {
        const double c0 = cpu_ms();
        const auto t0 = Clock::now();
        planner.plan(closed, places[0], places[b], out);
        times.push_back(ms_since(t0));
        cpu.push_back(cpu_ms() - c0);
      }
    }
    report("plan, all doors closed (wall)", times);
    report("plan, all doors closed (cpu)", cpu);
  }
  {
    std::vector<double> times, cpu;
    for (int k = 0; k < reps * 10; ++k) {
      const double c0 = cpu_ms();
      const auto t0 = Clock::now();
      cm.update(0.1 * k);
      times.push_back(ms_since(t0));
      cpu.push_back(cpu_ms() - c0);
    }
    report("costmap update (wall)", times);
    report("costmap update (cpu)", cpu);
  }
  {
    msgs::LaserScan scan;
    scan.angle_min = -2.0;
    scan.angle_increment = 4.0 / 999.0;
    scan.range_min = 0.01f;
    scan.range_max = 10.0f;
    scan.count = 1000;
    for (uint32_t i = 0; i < 1000; ++i) scan.ranges[i] = 2.0f + 1.5f * std::sin(0.01f * i);
    std::vector<double> times, cpu;
    for (int k = 0; k < reps * 10; ++k) {
      const double c0 = cpu_ms();
      const auto t0 = Clock::now();
      cm.mark_scan(places[0], scan, 0.1 * k);
      times.push_back(ms_since(t0));
      cpu.push_back(cpu_ms() - c0);
    }
    report("mark_scan 1000 beams (wall)", times);
    report("mark_scan 1000 beams (cpu)", cpu);
  }
  return 0;
}
