// The safety monitor on the bus: the only writer of base/cmd. Reads the raw base scan and odometry
// (never beliefs), the controller's request, obstacles (advisory) and thread heartbeats; runs at its
// period and on every new scan and request, so it acts even when every other thread is silent.
// Its command reaches the base in-process (command_to()), never through the bus: base/cmd is
// published only for others to watch. It trusts only its own base: scans and odometry from any
// other publisher are refused, the request has one owner at a time (rt::OwnerGate), and any
// base/cmd that is not its own is counted. Each shows in the status (foreign_publisher, refused_*).
#pragma once

#include "rt/bus.hpp"
#include "rt/latest_value.hpp"
#include "rt/owner_gate.hpp"
#include "rt/task.hpp"
#include "safety/safety_monitor.hpp"

namespace pp::nodes {

class SafetyNode final : public rt::Task {
 public:
  SafetyNode(rt::Bus& bus, rt::TaskSpec spec, const safety::SafetyParams& params);
  void step(rt::Nanos now) noexcept override;
  const msgs::SafetyStatus& last_status() const noexcept { return status_; }

  // The base's own publishers: from now on scans and odometry from anyone else are refused.
  // Call before the executor runs.
  void accept_inputs_from(rt::Origin scan, rt::Origin odometry) noexcept;
  // Where each cycle's command goes: the base's own input (the base owns it, so that a base
  // thread never outlives what it reads). Before the executor runs.
  void command_to(rt::LatestValue<msgs::BaseCommand>& base_input) noexcept { to_base_ = &base_input; }

 private:
  void note_refusals(rt::Nanos now) noexcept;

  rt::Subscriber<msgs::LaserScan> scan_;
  rt::Subscriber<msgs::Odometry> odom_;
  rt::Subscriber<msgs::BaseCommand> request_;
  rt::Subscriber<msgs::Obstacles> obstacles_;
  rt::Subscriber<msgs::ThreadHealth> health_;
  rt::Subscriber<msgs::BaseCommand> commands_seen_;  // base/cmd as the base sees it
  rt::LatestValue<msgs::BaseCommand>* to_base_ = nullptr;
  rt::Publisher<msgs::BaseCommand> command_pub_;  // for others to watch
  rt::Publisher<msgs::SafetyStatus> status_pub_;
  rt::OwnerGate request_owner_;
  safety::SafetyMonitor monitor_;
  msgs::SafetyStatus status_{};
  uint64_t foreign_commands_ = 0;
  uint64_t refusals_reported_ = 0;
  rt::Nanos foreign_until_ = 0;  // the fault stays raised until then
};

// Binds a base (nodes::SimNode, ros_link::RosBase) to its safety monitor: the base obeys the
// monitor alone, and the monitor trusts that base's scans and odometry alone. Before the executor runs.
template <typename Base>
void bind_base(Base& base, SafetyNode& safety) noexcept {
  safety.command_to(base.command_input());
  safety.accept_inputs_from(base.scan_origin(), base.odometry_origin());
}

}  // namespace pp::nodes
