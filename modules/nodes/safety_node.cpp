// SafetyNode: feed every new input to the monitor, then publish its one command and its status.
#include "nodes/safety_node.hpp"

#include "msgs/topics.hpp"

namespace pp::nodes {

SafetyNode::SafetyNode(rt::Bus& bus, rt::TaskSpec spec, const safety::SafetyParams& params)
    : rt::Task(std::move(spec)),
      scan_(bus, topics::kBaseScan),
      odom_(bus, topics::kBaseOdom),
      request_(bus, topics::kCommandRequest),
      obstacles_(bus, topics::kObstacles),
      health_(bus, topics::kHealth, rt::QueueKind::queued, 64),
      command_pub_(bus, topics::kBaseCommand),
      status_pub_(bus, topics::kSafetyStatus),
      monitor_(params) {
  wake_on(scan_);
  wake_on(request_);
}

void SafetyNode::step(rt::Nanos now) noexcept {
  if (odom_.update()) monitor_.on_odometry(*odom_.latest());
  if (scan_.update()) monitor_.on_scan(*scan_.latest());
  if (request_.update()) monitor_.on_request(*request_.latest());
  if (obstacles_.update()) monitor_.on_obstacles(*obstacles_.latest());
  health_.drain([&](const msgs::ThreadHealth& h) { monitor_.on_health(h); });

  msgs::BaseCommand command = monitor_.step(now, status_);
  command.header.stamp_ns = now;
  command.source = msgs::CommandSource::safety;
  command_pub_.publish(command);
  status_.header.stamp_ns = now;
  status_pub_.publish(status_);
}

}  // namespace pp::nodes
