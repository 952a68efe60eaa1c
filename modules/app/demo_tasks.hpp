// The demo's tasks: a 30 Hz laser source, a 100 Hz odometry source, and a consumer woken by both
// (and at least every period) that reads the newest samples, checks their age and sequence, and
// answers with a velocity request. They exercise the bus and the runtime without a simulator.
#pragma once

#include <cstdint>

#include "msgs/all.hpp"
#include "rt/bus.hpp"
#include "rt/task.hpp"

namespace pp::app {

// A robot turning on the spot at (1, 0.5) in a 4 m x 3 m room centred on the origin.
class DemoScanSource final : public rt::Task {
 public:
  DemoScanSource(rt::Bus& bus, rt::TaskSpec spec);
  void step(rt::Nanos now) noexcept override;
  uint64_t published() const noexcept { return pub_.sequence() - pub_.failures(); }

 private:
  rt::Publisher<msgs::LaserScan> pub_;
};

class DemoOdometrySource final : public rt::Task {
 public:
  DemoOdometrySource(rt::Bus& bus, rt::TaskSpec spec);
  void step(rt::Nanos now) noexcept override;
  uint64_t published() const noexcept { return pub_.sequence() - pub_.failures(); }

 private:
  rt::Publisher<msgs::Odometry> pub_;
  rt::Nanos last_ = -1;
  double theta_ = 0.0;
};

class DemoConsumer final : public rt::Task {
 public:
  DemoConsumer(rt::Bus& bus, rt::TaskSpec spec, rt::Nanos scan_period);
  void step(rt::Nanos now) noexcept override;

  const rt::Subscriber<msgs::LaserScan>& scans() const noexcept { return scan_; }
  const rt::Subscriber<msgs::Odometry>& odometry() const noexcept { return odom_; }
  uint64_t stale_cycles() const noexcept { return stale_; }

 private:
  rt::Subscriber<msgs::LaserScan> scan_;
  rt::Subscriber<msgs::Odometry> odom_;
  rt::Publisher<msgs::BaseCommand> request_;
  rt::Nanos scan_period_;
  uint64_t stale_ = 0;
};

// The turn rate of the demo robot (rad/s), shared by the scan and odometry sources.
constexpr double kDemoTurnRate = 0.3;

// The demo's own topics: never the base's, so a demo on an external bus cannot feed a running
// controller fake scans or send the safety monitor requests.
constexpr msgs::Topic<msgs::LaserScan> kDemoScan{"demo/scan"};
constexpr msgs::Topic<msgs::Odometry> kDemoOdom{"demo/odom"};
constexpr msgs::Topic<msgs::BaseCommand> kDemoRequest{"demo/cmd"};

}  // namespace pp::app
