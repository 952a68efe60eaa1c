// ScanInterpreter: beam classification, polar to Cartesian, and each scan flag with its counter.
#include "sensing/scan_interpreter.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>

using namespace pp;
using namespace pp::sensing;

namespace {

std::unique_ptr<msgs::LaserScan> uniform_scan(float range, int64_t stamp_ns) {
  auto s = std::make_unique<msgs::LaserScan>();
  s->header.stamp_ns = stamp_ns;
  msgs::set_pico_geometry(*s);
  for (uint32_t i = 0; i < s->count; ++i) s->ranges[i] = range + 0.001f * static_cast<float>(i % 7);
  return s;
}

}  // namespace

TEST_CASE("a clean scan is good and becomes robot-frame points", "[scan]") {
  ScanInterpreter interp;
  auto scan = uniform_scan(2.0f, 1000);
  auto pts = std::make_unique<ScanPoints>();
  const ScanCheck c = interp.interpret(*scan, *pts);
  CHECK(c.good);
  CHECK(c.beams == 1000);
  CHECK(c.valid == 1000);
  CHECK(pts->count == 1000);
  CHECK(pts->stamp_ns == 1000);
  // Beam 0 at angle_min, beam 999 at angle_min + 999 * increment = +2.
  CHECK(pts->items[0].beam == 0);
  CHECK(pts->items[0].p.x == Approx(2.0 * std::cos(-2.0)).margin(1e-6));
  CHECK(pts->items[0].p.y == Approx(2.0 * std::sin(-2.0)).margin(1e-6));
  const double r999 = scan->ranges[999];
  CHECK(pts->items[999].angle == Approx(2.0).margin(1e-12));
  CHECK(pts->items[999].p.x == Approx(r999 * std::cos(2.0)).margin(1e-9));
  CHECK(pts->items[999].p.y == Approx(r999 * std::sin(2.0)).margin(1e-9));
  CHECK(interp.counters().scans == 1);
  CHECK(interp.counters().flagged == 0);
}

TEST_CASE("every bad-beam kind is classified and left out of the points", "[scan]") {
  ScanInterpreter interp;
  auto scan = uniform_scan(3.0f, 1000);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  scan->ranges[0] = 0.0f;    // the course simulator's "no return"
  scan->ranges[1] = 0.005f;  // below range_min
  scan->ranges[2] = -1.0f;   // negative: below range_min
  scan->ranges[3] = 10.5f;   // above range_max
  scan->ranges[4] = nan;
  scan->ranges[5] = inf;
  scan->ranges[6] = -inf;
  scan->ranges[7] = 10.0f;  // exactly range_max: valid
  scan->ranges[8] = 0.02f;  // just above range_min: valid
  auto pts = std::make_unique<ScanPoints>();
  const ScanCheck c = interp.interpret(*scan, *pts);
  CHECK(c.below_min == 3);
  CHECK(c.above_max == 1);
  CHECK(c.nan == 1);
  CHECK(c.inf == 2);
  CHECK(c.valid == 993);
  CHECK(c.good);  // 993 valid beams are plenty
  CHECK(pts->count == 993);
  CHECK(pts->beam_class[0] == BeamClass::kBelowMin);
  CHECK(pts->beam_class[1] == BeamClass::kBelowMin);
  CHECK(pts->beam_class[2] == BeamClass::kBelowMin);
  CHECK(pts->beam_class[3] == BeamClass::kAboveMax);
  CHECK(pts->beam_class[4] == BeamClass::kNan);
  CHECK(pts->beam_class[5] == BeamClass::kInf);
  CHECK(pts->beam_class[6] == BeamClass::kInf);
  CHECK(pts->beam_class[7] == BeamClass::kValid);
  CHECK(pts->beam_class[8] == BeamClass::kValid);
  // The first points are beams 7 and 8: the bad beams made none.
  CHECK(pts->items[0].beam == 7);
  CHECK(pts->items[0].range == Approx(10.0));
  CHECK(pts->items[1].beam == 8);

  CHECK(classify_beam(0.5f, 0.01, 10.0) == BeamClass::kValid);
  CHECK(classify_beam(nan, 0.01, 10.0) == BeamClass::kNan);
  CHECK(classify_beam(-inf, 0.01, 10.0) == BeamClass::kInf);
}

TEST_CASE("too few valid beams flag the scan", "[scan]") {
  ScanInterpreter interp;  // min_valid_fraction 0.1 of 1000 beams: 100 needed
  auto pts = std::make_unique<ScanPoints>();
  auto scan = uniform_scan(0.0f, 1000);
  for (uint32_t i = 0; i < 1000; ++i) scan->ranges[i] = 0.0f;
  for (uint32_t i = 0; i < 99; ++i) scan->ranges[i * 10] = 2.0f + 0.01f * i;
  ScanCheck c = interp.interpret(*scan, *pts);
  CHECK(c.valid == 99);
  CHECK(c.too_few_valid);
  CHECK_FALSE(c.good);
  CHECK(pts->count == 99);  // still filled, for a caller who wants to look

  scan->header.stamp_ns = 2000;
  scan->ranges[5] = 1.0f;  // the 100th valid beam
  c = interp.interpret(*scan, *pts);
  CHECK(c.valid == 100);
  CHECK_FALSE(c.too_few_valid);
  CHECK(c.good);
  CHECK(interp.counters().too_few_valid == 1);
  CHECK(interp.counters().flagged == 1);
  CHECK(interp.counters().scans == 2);
}

TEST_CASE("a stamp not after the previous one flags the scan", "[scan]") {
  ScanInterpreter interp;
  auto pts = std::make_unique<ScanPoints>();
  auto a = uniform_scan(2.0f, 5000);
  CHECK(interp.interpret(*a, *pts).good);

  auto same = uniform_scan(2.5f, 5000);
  ScanCheck c = interp.interpret(*same, *pts);
  CHECK(c.non_monotonic_stamp);
  CHECK_FALSE(c.good);

  auto older = uniform_scan(2.6f, 4000);
  c = interp.interpret(*older, *pts);
  CHECK(c.non_monotonic_stamp);
  CHECK_FALSE(c.good);

  // The reference stays the last accepted stamp (5000), not the rejected 4000.
  auto between = uniform_scan(2.7f, 4500);
  CHECK(interp.interpret(*between, *pts).non_monotonic_stamp);

  auto newer = uniform_scan(2.8f, 6000);
  c = interp.interpret(*newer, *pts);
  CHECK_FALSE(c.non_monotonic_stamp);
  CHECK(c.good);
  CHECK(interp.counters().non_monotonic_stamp == 3);
  CHECK(interp.counters().flagged == 3);
}

TEST_CASE("metadata that contradicts the configured sensor flags the scan", "[scan]") {
  auto pts = std::make_unique<ScanPoints>();
  auto check = [&](void (*edit)(msgs::LaserScan&)) {
    ScanInterpreter interp;
    auto s = uniform_scan(2.0f, 1000);
    edit(*s);
    const ScanCheck c = interp.interpret(*s, *pts);
    CHECK(interp.counters().metadata_mismatch == (c.metadata_mismatch ? 1u : 0u));
    return c;
  };
  ScanCheck c = check([](msgs::LaserScan&) {});
  CHECK_FALSE(c.metadata_mismatch);
  CHECK(c.good);

  c = check([](msgs::LaserScan& s) { s.count = 999; });
  CHECK(c.metadata_mismatch);
  CHECK_FALSE(c.good);
  CHECK(c.beams == 999);
  c = check([](msgs::LaserScan& s) { s.count = 5000; });  // more than the message holds
  CHECK(c.metadata_mismatch);
  CHECK(c.beams == msgs::LaserScan::kMaxBeams);
  c = check([](msgs::LaserScan& s) { s.angle_min = -1.9; });
  CHECK(c.metadata_mismatch);
  c = check([](msgs::LaserScan& s) { s.angle_increment = 4.0 / 1000.0; });
  CHECK(c.metadata_mismatch);
  c = check([](msgs::LaserScan& s) { s.angle_increment = std::nan(""); });
  CHECK(c.metadata_mismatch);
  CHECK(pts->count == 0);  // no geometry from NaN angles
  c = check([](msgs::LaserScan& s) { s.range_min = 0.1f; });
  CHECK(c.metadata_mismatch);
  c = check([](msgs::LaserScan& s) { s.range_max = 30.0f; });
  CHECK(c.metadata_mismatch);
  c = check([](msgs::LaserScan& s) { s.range_max = std::numeric_limits<float>::quiet_NaN(); });
  CHECK(c.metadata_mismatch);
  // Within tolerance: float storage of the limits and rounding of the increment.
  c = check([](msgs::LaserScan& s) {
    s.angle_increment += 1e-9;
    s.range_max = 10.0005f;
  });
  CHECK_FALSE(c.metadata_mismatch);
  CHECK(c.good);
}

TEST_CASE("a scan identical to the previous one with a new stamp is frozen", "[scan]") {
  auto pts = std::make_unique<ScanPoints>();
  ScanInterpreter interp;
  auto s = uniform_scan(2.0f, 1000);
  CHECK(interp.interpret(*s, *pts).good);
  s->header.stamp_ns = 2000;
  ScanCheck c = interp.interpret(*s, *pts);
  CHECK(c.frozen);
  CHECK_FALSE(c.good);
  s->header.stamp_ns = 3000;
  CHECK(interp.interpret(*s, *pts).frozen);  // still frozen
  s->header.stamp_ns = 4000;
  s->ranges[321] += 0.01f;  // one beam changed: the sensor is alive
  c = interp.interpret(*s, *pts);
  CHECK_FALSE(c.frozen);
  CHECK(c.good);
  CHECK(interp.counters().frozen == 2);

  // A repeated stamp is a stamp problem, not a frozen sensor.
  c = interp.interpret(*s, *pts);
  CHECK(c.non_monotonic_stamp);
  CHECK_FALSE(c.frozen);

  ScanParams p;
  p.frozen_repeats = 2;
  ScanInterpreter two(p);
  s->header.stamp_ns = 10000;
  CHECK(two.interpret(*s, *pts).good);
  s->header.stamp_ns = 11000;
  CHECK_FALSE(two.interpret(*s, *pts).frozen);
  s->header.stamp_ns = 12000;
  CHECK(two.interpret(*s, *pts).frozen);

  p.frozen_repeats = 0;  // disabled
  ScanInterpreter off(p);
  s->header.stamp_ns = 20000;
  off.interpret(*s, *pts);
  s->header.stamp_ns = 21000;
  CHECK(off.interpret(*s, *pts).good);
}

TEST_CASE("the sensor pose moves the points into the robot frame", "[scan]") {
  ScanParams p;
  p.sensor_pose = {0.1, 0.0, kPi / 2};
  ScanInterpreter interp(p);
  auto s = uniform_scan(1.0f, 1);
  for (uint32_t i = 0; i < s->count; ++i) s->ranges[i] = 1.0f;
  auto pts = std::make_unique<ScanPoints>();
  interp.interpret(*s, *pts);
  // Beam at angle -2 in the sensor frame points at -2 + pi/2 in the robot frame.
  CHECK(pts->items[0].p.x == Approx(0.1 + std::cos(-2.0 + kPi / 2)).margin(1e-6));
  CHECK(pts->items[0].p.y == Approx(std::sin(-2.0 + kPi / 2)).margin(1e-6));
}
