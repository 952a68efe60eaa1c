// Latency of one Localizer::on_scan with a 1000-beam scan, on the tests' synthetic L-shaped room
// and on the shipped hospital map: converged and moving (filter update + refinement), converged
// and still (refinement only), and unconverged with the full particle set (global spread).
// Reports p50/p99/max in microseconds of wall time, and the p50/p99 of the thread's CPU time (the
// machine is shared: wall time includes preemption, CPU time does not). Never fails.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "sim_fixture.hpp"

using namespace pp;
using namespace pp::loctest;
using Clock = std::chrono::steady_clock;

namespace {

double cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
}

struct Timing {
  std::vector<double> wall, cpu;
};

template <typename F>
void measure(Timing& t, F&& f) {
  const double c = cpu_us();
  const auto a = Clock::now();
  f();
  t.wall.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
  t.cpu.push_back(cpu_us() - c);
}

void print(const char* map_name, const char* name, Timing& t) {
  std::sort(t.wall.begin(), t.wall.end());
  std::sort(t.cpu.begin(), t.cpu.end());
  const auto at = [](const std::vector<double>& v, double q) {
    return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
  };
  std::printf("%-9s %-38s n=%5zu wall p50=%7.1f p99=%7.1f max=%7.1f us | cpu p50=%7.1f p99=%7.1f us\n", map_name,
              name, t.wall.size(), at(t.wall, 0.5), at(t.wall, 0.99), t.wall.back(), at(t.cpu, 0.5), at(t.cpu, 0.99));
}

// start: inside the start area; step: the robot-frame move of the "moving" case, reversed every
// 60 scans so the robot stays in free space.
void bench(const char* name, const map::Map& m, const World& world, Pose2 start, Pose2 step) {
  localization::LocalizationParams p;
  const auto t0 = Clock::now();
  localization::Localizer loc(m, p);
  const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  std::printf("%-9s field %d x %d cells at %.3f m, %zu free cells, built in %.1f ms\n", name, loc.field().rows(),
              loc.field().cols(), p.field_resolution, loc.field().free_cells().size(), build_ms);
  localization::Rng rng(99);
  msgs::LaserScan scan{};
  msgs::Odometry odom{};
  Pose2 truth = start, od{};
  const auto feed_odom = [&](const Pose2& d) {
    truth = compose(truth, d);
    od = compose(od, d);
    odom.x = od.x, odom.y = od.y, odom.theta = od.theta;
    loc.on_odometry(odom);
  };
  for (int k = 0; k < 60; ++k) {
    feed_odom({0.0, 0.0, 0.02});
    cast_scan(world, truth, 0.01, rng, scan);
    loc.on_scan(scan);
  }
  if (!loc.estimate().converged) std::printf("%-9s (not converged after 60 scans)\n", name);

  const int kSamples = 2000;
  Timing moving, still, unconverged;
  for (int k = 0; k < kSamples; ++k) {
    const double dir = (k / 60) % 2 == 0 ? 1.0 : -1.0;
    feed_odom({step.x * dir, step.y * dir, step.theta * dir});
    cast_scan(world, truth, 0.01, rng, scan);
    measure(moving, [&] { loc.on_scan(scan); });
  }
  for (int k = 0; k < kSamples; ++k) {
    cast_scan(world, truth, 0.01, rng, scan);
    measure(still, [&] { loc.on_scan(scan); });
  }
  const bool tracked = loc.estimate().converged;
  for (int k = 0; k < kSamples / 4; ++k) {
    loc.relocalize_global();
    cast_scan(world, truth, 0.01, rng, scan);
    measure(unconverged, [&] { loc.on_scan(scan); });
  }
  if (!tracked) std::printf("%-9s (lost track during the converged runs)\n", name);
  print(name, "on_scan converged, moving (filter+refine)", moving);
  print(name, "on_scan converged, still (refine only)", still);
  print(name, "on_scan unconverged, 5000 particles", unconverged);
}

}  // namespace

int main() {
  const map::Map room = make_test_map();
  bench("l_room", room, world_from_map(room, true), {1.3, 1.45, 0.4}, {0.025, 0.0, 0.0});
  const auto hospital = map::load_map(std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json");
  if (hospital.ok()) {
    // Up and down the hallway from the start area.
    bench("hospital", *hospital, world_from_map(*hospital, false), {3.25, -2.5, 1.5708}, {0.025, 0.0, 0.0});
  } else {
    std::printf("hospital map not loaded: %s\n", hospital.error().c_str());
  }
  return 0;
}
