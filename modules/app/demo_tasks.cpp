// The demo tasks' cycles: synthetic scans by ray casting in a box room, integrated odometry, and
// the consumer's checks. Nothing here allocates or blocks.
#include "app/demo_tasks.hpp"

#include <algorithm>
#include <cmath>

#include "core/robot.hpp"
#include "rt/log.hpp"

namespace pp::app {

namespace {
constexpr double kRoomHalfX = 2.0, kRoomHalfY = 1.5;
constexpr double kRobotX = 1.0, kRobotY = 0.5;

// Distance from the robot to the room's walls along heading a.
double ray_to_wall(double a) {
  const double dx = std::cos(a), dy = std::sin(a);
  double t = robot::kLaserRangeMax;
  if (dx > 1e-9) t = std::min(t, (kRoomHalfX - kRobotX) / dx);
  if (dx < -1e-9) t = std::min(t, (-kRoomHalfX - kRobotX) / dx);
  if (dy > 1e-9) t = std::min(t, (kRoomHalfY - kRobotY) / dy);
  if (dy < -1e-9) t = std::min(t, (-kRoomHalfY - kRobotY) / dy);
  return t;
}
}  // namespace

DemoScanSource::DemoScanSource(rt::Bus& bus, rt::TaskSpec spec) : Task(std::move(spec)), pub_(bus, kDemoScan) {}

void DemoScanSource::step(rt::Nanos now) noexcept {
  const double heading = kDemoTurnRate * rt::to_seconds(now);
  pub_.publish_in_place([&](msgs::LaserScan& s) {
    s.header.stamp_ns = now;
    msgs::set_pico_geometry(s);
    for (uint32_t i = 0; i < s.count; ++i) {
      s.ranges[i] = static_cast<float>(ray_to_wall(heading + s.angle_min + i * s.angle_increment));
    }
  });
}

DemoOdometrySource::DemoOdometrySource(rt::Bus& bus, rt::TaskSpec spec) : Task(std::move(spec)), pub_(bus, kDemoOdom) {}

void DemoOdometrySource::step(rt::Nanos now) noexcept {
  if (last_ >= 0) theta_ = wrap_angle(theta_ + kDemoTurnRate * rt::to_seconds(now - last_));
  last_ = now;
  msgs::Odometry m;
  m.header.stamp_ns = now;
  m.theta = theta_;
  m.w = kDemoTurnRate;
  pub_.publish(m);
}

DemoConsumer::DemoConsumer(rt::Bus& bus, rt::TaskSpec spec, rt::Nanos scan_period)
    : Task(std::move(spec)),
      scan_(bus, kDemoScan),
      odom_(bus, kDemoOdom),
      request_(bus, kDemoRequest),
      scan_period_(scan_period) {
  wake_on(scan_);
  wake_on(odom_);
}

void DemoConsumer::step(rt::Nanos now) noexcept {
  odom_.update();
  if (scan_.update()) {
    const msgs::LaserScan& s = *scan_.latest();
    uint32_t nearest = 0;
    for (uint32_t i = 1; i < s.count; ++i) {
      if (s.ranges[i] < s.ranges[nearest]) nearest = i;
    }
    const double range = s.ranges[nearest];
    if (s.header.seq % 30 == 0) {
      rt::log_info("demo_consume: scan %llu: nearest wall %.2f m at %+.2f rad; odometry %+.2f rad",
                   static_cast<unsigned long long>(s.header.seq), range, s.angle_min + nearest * s.angle_increment,
                   odom_.latest() ? odom_.latest()->theta : 0.0);
    }
    msgs::BaseCommand c;
    c.header.stamp_ns = now;
    c.vx = std::clamp(range - 0.3, 0.0, robot::kMaxSpeed);
    c.source = msgs::CommandSource::control;
    request_.publish(c);
  }
  // Two scan periods without a new scan: the data is stale (the source stopped or lags).
  if (scan_.latest() != nullptr && scan_.age(now) > 2 * scan_period_) ++stale_;
}

}  // namespace pp::app
