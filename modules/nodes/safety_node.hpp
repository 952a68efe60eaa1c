// The safety monitor on the bus: the only writer of base/cmd. Reads the raw base scan and odometry
// (never beliefs), the controller's request, obstacles (advisory) and thread heartbeats; runs at its
// period and on every new scan and request, so it acts even when every other thread is silent.
#pragma once

#include "rt/bus.hpp"
#include "rt/task.hpp"
#include "safety/safety_monitor.hpp"

namespace pp::nodes {

class SafetyNode final : public rt::Task {
 public:
  SafetyNode(rt::Bus& bus, rt::TaskSpec spec, const safety::SafetyParams& params);
  void step(rt::Nanos now) noexcept override;
  const msgs::SafetyStatus& last_status() const noexcept { return status_; }

 private:
  rt::Subscriber<msgs::LaserScan> scan_;
  rt::Subscriber<msgs::Odometry> odom_;
  rt::Subscriber<msgs::BaseCommand> request_;
  rt::Subscriber<msgs::Obstacles> obstacles_;
  rt::Subscriber<msgs::ThreadHealth> health_;
  rt::Publisher<msgs::BaseCommand> command_pub_;
  rt::Publisher<msgs::SafetyStatus> status_pub_;
  safety::SafetyMonitor monitor_;
  msgs::SafetyStatus status_{};
};

}  // namespace pp::nodes
