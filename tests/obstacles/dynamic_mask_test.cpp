// The people mask: beams ending on a dynamic track (predicted to the scan's instant) become "no
// return", or the fill asked for; beams on static tracks, on slow ones when asked, beyond the track
// or before its stamp's prediction are kept.
#include "obstacles/dynamic_mask.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>

using namespace pp;

namespace {

// 1000 beams over +-2 rad, each ending 3 m away, stamped at 1 s.
std::unique_ptr<msgs::LaserScan> ring_scan() {
  auto s = std::make_unique<msgs::LaserScan>();
  s->header.stamp_ns = 1000000000;
  s->count = 1000;
  s->angle_min = -2.0f;
  s->angle_increment = static_cast<float>(4.0 / 999.0);
  s->range_min = 0.01f;
  s->range_max = 10.0f;
  for (uint32_t i = 0; i < s->count; ++i) s->ranges[i] = 3.0f;
  return s;
}

msgs::Obstacle person(double x, double y, double vx, bool dynamic) {
  msgs::Obstacle o;
  o.x = x;
  o.y = y;
  o.vx = vx;
  o.length = o.width = 0.4;
  o.dynamic = dynamic;
  return o;
}

}  // namespace

TEST_CASE("dynamic mask: beams on a moving person become no return, a static box's stay", "[mask]") {
  const Pose2 robot{0.0, 0.0, 0.0};
  msgs::Obstacles obs;
  obs.header.stamp_ns = 500000000;  // half a second before the scan
  obs.count = 2;
  // Walking +y at 1 m/s: 0.5 m on by the scan, at (3, 0) where the beams straight ahead end.
  obs.items[0] = person(3.0, -0.5, 0.0, true);
  obs.items[0].vy = 1.0;
  obs.items[1] = person(0.0, 3.0, 0.0, false);  // a static box straight left
  auto scan = ring_scan();
  const uint32_t masked = obstacles::mask_dynamic_beams(robot, obs, 0.1, *scan);
  // The disc of radius 0.28 + 0.1 round (3, 0) covers about 2 * 0.38 / 3 rad of the 3 m ring.
  CHECK(masked > 50);
  CHECK(masked < 80);
  CHECK(scan->ranges[499] < scan->range_min);  // straight ahead: masked
  CHECK(scan->ranges[0] == 3.0f);              // far right: kept
  const int left = static_cast<int>(std::lround((kPi / 2 + 2.0) / (4.0 / 999.0)));
  CHECK(scan->ranges[left] == 3.0f);  // the static box: kept
  // Not predicted: the same person at its old place masks other beams (below the axis).
  obs.items[0].vy = 0.0;
  auto unpredicted = ring_scan();
  obstacles::mask_dynamic_beams(robot, obs, 0.1, *unpredicted);
  CHECK(unpredicted->ranges[499] == 3.0f);
  // Filled with NaN ("nothing known", as the control node remembers scans): the same beams.
  obs.items[0].vy = 1.0;
  auto unknown = ring_scan();
  CHECK(obstacles::mask_dynamic_beams(robot, obs, 0.1, *unknown, std::numeric_limits<float>::quiet_NaN()) == masked);
  CHECK(std::isnan(unknown->ranges[499]));
  CHECK(unknown->ranges[0] == 3.0f);
  // A dynamic object slower than min_speed is kept (it may stop where it is): at 1 m/s it is masked
  // with min_speed 0.9, not with 1.1.
  auto fast = ring_scan();
  CHECK(obstacles::mask_dynamic_beams(robot, obs, 0.1, *fast, 0.0f, 0.9) == masked);
  auto slow = ring_scan();
  CHECK(obstacles::mask_dynamic_beams(robot, obs, 0.1, *slow, 0.0f, 1.1) == 0);
  CHECK(slow->ranges[499] == 3.0f);
}
