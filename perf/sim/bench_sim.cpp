// picopilot_bench_sim: the world alone for 60 s simulated on a hospital map (100 Hz base steps with
// a constant command, 30 Hz scans and odometry, 100 Hz clearance queries as the referee needs) and
// prints the wall time and per-call percentiles in microseconds. A benchmark: it never fails.
//   picopilot_bench_sim [MAP.json] [seconds]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/synthetic_maps.hpp"
#include "sim/world.hpp"
#ifdef PICOPILOT_HAVE_MAP_LOADER
#include "map/map.hpp"
#endif

using namespace pp;
using Clock = std::chrono::steady_clock;

namespace {

double us_since(Clock::time_point t0) { return std::chrono::duration<double, std::micro>(Clock::now() - t0).count(); }

struct Stats {
  std::vector<double> samples;
  double pct(double p) const {
    if (samples.empty()) return 0.0;
    std::vector<double> s = samples;
    std::sort(s.begin(), s.end());
    return s[std::min(s.size() - 1, static_cast<size_t>(p * static_cast<double>(s.size())))];
  }
  double total() const {
    double t = 0;
    for (double x : samples) t += x;
    return t;
  }
  void print(const char* name) const {
    std::printf("  %-22s n=%-6zu p50 %8.2f us  p99 %8.2f us  max %8.2f us  total %8.1f ms\n", name, samples.size(),
                pct(0.5), pct(0.99), pct(1.0), total() / 1000.0);
  }
};

}  // namespace

// Long on purpose, as every benchmark runner here: set up, measure and print in the order they run,
// so the measurement can be checked by reading it once.
// NOLINTNEXTLINE(readability-function-size)
int main(int argc, char** argv) {
  map::Map m;
  std::string map_name = "built-in hospital_like";
#ifdef PICOPILOT_HAVE_MAP_LOADER
  const std::string path = argc > 1 ? argv[1] : std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json";
  auto loaded = map::load_map(path);
  if (loaded) {
    m = *loaded;
    map_name = path;
  } else {
    std::printf("note: %s; using the built-in map\n", loaded.error().c_str());
    m = sim::hospital_like();
  }
#else
  m = sim::hospital_like();
#endif
  const double seconds = argc > 2 ? std::atof(argv[2]) : 60.0;

  scenario::Scenario sc;
  sc.mission = scenario::Mission::drive;
  sc.seed = 1;
  if (m.start_area)
    sc.random_start = true;
  else
    sc.start = {0.5 * (m.bounds.min_x + m.bounds.max_x), 0.5 * (m.bounds.min_y + m.bounds.max_y), 0.0};
  // Something that moves, so the dynamic part of the ray casting is exercised too.
  const double cx = 0.5 * (m.bounds.min_x + m.bounds.max_x), cy = 0.5 * (m.bounds.min_y + m.bounds.max_y);
  scenario::Person q;
  q.waypoints = {{cx - 1.0, cy - 1.0}, {cx + 1.0, cy + 1.0}};
  sc.people.push_back(q);
  scenario::Actor a;
  a.init_pose = {cx + 1.0, cy - 1.0, 0.0};
  a.final_pose = {cx + 1.0, cy + 1.0, 0.0};
  a.repeat = true;
  a.trigger_radius = 100.0;
  sc.actors.push_back(a);
  scenario::Box b;
  b.pose = {cx - 1.0, cy + 1.0, 0.3};
  sc.boxes.push_back(b);

  auto made = sim::World::create(m, sc);
  if (!made) {
    std::printf("cannot build the world: %s\n", made.error().c_str());
    return 0;
  }
  sim::World& w = *made;
  size_t door_segments = 0;
  for (int d = 0; d < w.door_count(); ++d) door_segments += w.door_sides(d).size();

  Stats scan_us, step_us, odom_us, clearance_us;
  msgs::LaserScan scan;
  msgs::Odometry odom;
  const int64_t end = static_cast<int64_t>(seconds * 1e9);
  const int64_t base_period = 10'000'000;  // 100 Hz
  int64_t next_scan = 0;
  int64_t scans = 0, delivered = 0;
  const auto t_start = Clock::now();
  for (int64_t t = 0; t <= end; t += base_period) {
    auto t0 = Clock::now();
    w.command(0.3, 0.0, 0.2, t);
    w.advance_to(t);
    step_us.samples.push_back(us_since(t0));
    while (next_scan <= t) {
      t0 = Clock::now();
      if (w.scan(next_scan, scan)) ++delivered;
      scan_us.samples.push_back(us_since(t0));
      t0 = Clock::now();
      w.odometry(next_scan, odom);
      odom_us.samples.push_back(us_since(t0));
      ++scans;
      next_scan = std::llround(static_cast<double>(scans) * (1e9 / 30.0));
    }
    t0 = Clock::now();
    volatile double c = w.clearance();
    (void)c;
    clearance_us.samples.push_back(us_since(t0));
  }
  const double wall_s = us_since(t_start) * 1e-6;

  std::printf("picopilot_bench_sim: %s\n", map_name.c_str());
  std::printf("  %zu static segments, %zu door segments, 1 box, 1 actor, 1 person; %d beams, substep %.1f ms\n",
              w.static_segments().size(), door_segments, w.params().beams, w.params().substep_ns * 1e-6);
  std::printf("  simulated %.1f s in %.3f s wall (%.1fx real time); %lld scans; contacts %llu\n", seconds, wall_s,
              seconds / wall_s, static_cast<long long>(delivered), static_cast<unsigned long long>(w.contact_events()));
  scan_us.print("scan (ray casting)");
  step_us.print("command+advance 10 ms");
  odom_us.print("odometry");
  clearance_us.print("clearance");
  std::printf("  ray casting: %.2f %% of real time at 30 Hz (p50)\n", scan_us.pct(0.5) * 30.0 / 1e4);
  return 0;
}
