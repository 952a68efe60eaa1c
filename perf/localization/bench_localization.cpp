// Latency of one Localizer::on_scan with a 1000-beam scan on the synthetic L-shaped room:
// converged and moving (filter update + refinement), converged and still (refinement only),
// and unconverged with the full particle set (global spread). Reports p50/p99/max in us.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "sim_fixture.hpp"

using namespace pp;
using namespace pp::loctest;
using Clock = std::chrono::steady_clock;

namespace {

void print(const char* name, std::vector<double>& us) {
  std::sort(us.begin(), us.end());
  const auto at = [&](double q) { return us[std::min(us.size() - 1, static_cast<size_t>(q * us.size()))]; };
  std::printf("%-40s n=%zu p50=%8.1f us  p99=%8.1f us  max=%8.1f us\n", name, us.size(), at(0.5), at(0.99), us.back());
}

}  // namespace

int main() {
  const map::Map m = make_test_map();
  localization::LocalizationParams p;
  const auto t0 = Clock::now();
  localization::Localizer loc(m, p);
  const double build_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  std::printf("field %d x %d cells at %.3f m, %zu free cells, built in %.1f ms\n", loc.field().rows(), loc.field().cols(),
              p.field_resolution, loc.field().free_cells().size(), build_ms);

  World world = world_from_map(m, true);
  localization::Rng rng(99);
  msgs::LaserScan scan{};
  msgs::Odometry odom{};
  Pose2 truth{1.3, 1.45, 0.4}, od{};
  const auto feed_odom = [&](const Pose2& d) {
    truth = compose(truth, d);
    od = compose(od, d);
    odom.x = od.x, odom.y = od.y, odom.theta = od.theta;
    loc.on_odometry(odom);
  };
  // Converge first.
  for (int k = 0; k < 60; ++k) {
    feed_odom({0.0, 0.0, 0.02});
    cast_scan(world, truth, 0.01, rng, scan);
    loc.on_scan(scan);
  }
  std::printf("converged=%d particles=%d\n", loc.estimate().converged, loc.estimate().particles);

  const int kSamples = 2000;
  std::vector<double> moving, still, unconverged;
  // Converged, moving 2.5 cm per scan back and forth along x (every scan runs the filter).
  for (int k = 0; k < kSamples; ++k) {
    const double dir = (k / 60) % 2 == 0 ? 1.0 : -1.0;
    feed_odom({0.025 * dir, 0.0, 0.0});
    cast_scan(world, truth, 0.01, rng, scan);
    const auto a = Clock::now();
    loc.on_scan(scan);
    moving.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
  }
  // Converged, standing still (refinement only).
  for (int k = 0; k < kSamples; ++k) {
    cast_scan(world, truth, 0.01, rng, scan);
    const auto a = Clock::now();
    loc.on_scan(scan);
    still.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
  }
  const bool was_converged = loc.estimate().converged;
  // Unconverged: particles spread over the whole free map (max_particles), first update.
  for (int k = 0; k < kSamples / 4; ++k) {
    loc.relocalize_global();
    cast_scan(world, truth, 0.01, rng, scan);
    const auto a = Clock::now();
    loc.on_scan(scan);
    unconverged.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
  }
  std::printf("still converged before the global runs: %d\n", was_converged);
  print("on_scan converged, moving (filter+refine)", moving);
  print("on_scan converged, still (refine only)", still);
  print("on_scan unconverged, 5000 particles", unconverged);
  return 0;
}
