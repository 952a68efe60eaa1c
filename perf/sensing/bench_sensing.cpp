// Latency of one full sensing step (ScanInterpreter::interpret + LineExtractor::extract) on a
// 1000-beam scan of a room, of OdometryInterpreter::update, and of one ObstacleTracker::update on the
// shipped hospital map with a box and a walking actor in view. Reports p50/p99/max in us.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "map/map.hpp"
#include "obstacles/obstacle_tracker.hpp"
#include "sensing/line_extractor.hpp"
#include "sensing/odometry_interpreter.hpp"
#include "sensing/scan_interpreter.hpp"
#include "synthetic_scan.hpp"

using namespace pp;
using Clock = std::chrono::steady_clock;

namespace {

void print(const char* name, std::vector<double>& us) {
  std::sort(us.begin(), us.end());
  const auto at = [&](double q) { return us[std::min(us.size() - 1, static_cast<size_t>(q * us.size()))]; };
  std::printf("%-46s n=%zu p50=%8.1f us  p99=%8.1f us  max=%8.1f us\n", name, us.size(), at(0.5), at(0.99), us.back());
}

double since_us(Clock::time_point a) { return std::chrono::duration<double, std::micro>(Clock::now() - a).count(); }

}  // namespace

// Long on purpose, as every benchmark runner here: each stage set up, measured and printed in the
// order it runs, so the measurement can be checked by reading it once.
// NOLINTNEXTLINE(readability-function-size)
int main() {
  const int kSamples = 2000;
  test::Noise noise(1);

  // Sensing step: a 5 x 4 m room with a box, the robot turning in place; scans precomputed.
  {
    std::vector<Segment> room{{{0, 0}, {5, 0}}, {{5, 0}, {5, 4}}, {{5, 4}, {0, 4}}, {{0, 4}, {0, 0}}};
    test::append(room, test::box({3.5, 1.0}, 0.4, 0.4));
    std::vector<std::unique_ptr<msgs::LaserScan>> scans;
    for (int k = 0; k < 64; ++k)
      scans.push_back(std::make_unique<msgs::LaserScan>(test::make_scan(room, {1.5, 2.0, 0.1 * k}, 0.01, noise, 0)));
    sensing::ScanInterpreter interp;
    sensing::LineExtractor extractor;
    auto pts = std::make_unique<sensing::ScanPoints>();
    auto lines = std::make_unique<sensing::Lines>();
    std::vector<double> interpret_us, extract_us, step_us;
    uint32_t line_count = 0;
    for (int k = 0; k < kSamples; ++k) {
      msgs::LaserScan& scan = *scans[static_cast<std::size_t>(k) % scans.size()];
      scan.header.stamp_ns = (k + 1) * 33333333LL;
      const auto a = Clock::now();
      interp.interpret(scan, *pts);
      const auto b = Clock::now();
      extractor.extract(*pts, *lines);
      extract_us.push_back(since_us(b));
      interpret_us.push_back(std::chrono::duration<double, std::micro>(b - a).count());
      step_us.push_back(since_us(a));
      line_count += lines->count;
    }
    std::printf("room scan: %.1f lines per scan on average, %llu flagged scans\n",
                static_cast<double>(line_count) / kSamples, static_cast<unsigned long long>(interp.counters().flagged));
    print("ScanInterpreter::interpret (1000 beams)", interpret_us);
    print("LineExtractor::extract", extract_us);
    print("sensing step (interpret + extract)", step_us);

    sensing::OdometryInterpreter odo;
    std::vector<double> odo_us;
    msgs::Odometry o;
    for (int k = 0; k < kSamples; ++k) {
      o.header.stamp_ns = (k + 1) * 33333333LL;
      o.x += 0.01;
      o.theta = wrap_angle(o.theta + 0.02);
      const auto a = Clock::now();
      odo.update(o);
      odo_us.push_back(since_us(a));
    }
    print("OdometryInterpreter::update", odo_us);
  }

  // World model on the hospital map: in the hallway, a box and an actor walking towards the robot.
  {
    auto loaded = map::load_map(std::string(PICOPILOT_SOURCE_DIR) + "/maps/hospital.json");
    if (!loaded.ok()) {
      std::printf("cannot load the hospital map: %s\n", loaded.error().c_str());
      return 0;
    }
    const map::Map& m = *loaded;
    const auto t0 = Clock::now();
    auto tracker = std::make_unique<obstacles::ObstacleTracker>(m);
    const double build_ms = since_us(t0) / 1000.0;
    std::printf("tracker: distance grid %d x %d cells at %.3f m, %d doors, built in %.1f ms\n", tracker->grid().rows(),
                tracker->grid().cols(), tracker->grid().resolution(), tracker->door_count(), build_ms);
    const std::vector<Segment> statics = map::static_segments(m);
    const Pose2 robot{3.25, -2.0, kPi / 2};
    std::vector<std::unique_ptr<msgs::LaserScan>> scans;
    const int kFrames = 90;
    for (int k = 0; k < kFrames; ++k) {
      std::vector<Segment> world = statics;
      test::append(world, map::door_segments(m, 0));  // one door closed
      test::append(world, test::box({3.6, 1.0}, 0.4, 0.4));
      test::append(world, test::box({3.0, 5.0 - 0.5 * k / 30.0}, 0.3, 0.3));
      scans.push_back(std::make_unique<msgs::LaserScan>(test::make_scan(world, robot, 0.01, noise, 0)));
    }
    sensing::ScanParams sp;
    sp.frozen_repeats = 0;  // the scans repeat in a loop
    sensing::ScanInterpreter interp(sp);
    auto pts = std::make_unique<sensing::ScanPoints>();
    auto out = std::make_unique<msgs::Obstacles>();
    std::vector<double> update_us;
    uint32_t published = 0;
    for (int k = 0; k < kSamples; ++k) {
      if (k % kFrames == 0) tracker->reset();  // the actor jumps back to its start
      msgs::LaserScan& scan = *scans[static_cast<std::size_t>(k % kFrames)];
      const int64_t t_ns = (k + 1) * 33333333LL;
      scan.header.stamp_ns = t_ns;
      interp.interpret(scan, *pts);
      const auto a = Clock::now();
      tracker->update(t_ns, *pts, robot, *out);
      update_us.push_back(since_us(a));
      published += out->count;
    }
    std::printf("tracker: %.2f obstacles published per update on average\n", static_cast<double>(published) / kSamples);
    print("ObstacleTracker::update (hospital, 2 objects)", update_us);
  }
  return 0;
}
