// SafetyNode: feed every new input to the monitor, then publish its one command and its status.
#include "nodes/safety_node.hpp"

#include <algorithm>
#include <limits>

#include "msgs/topics.hpp"

namespace pp::nodes {
namespace {

// Deep enough that a stranger flooding a topic between two cycles does not push the base's own
// samples out of the queue before the monitor takes them.
constexpr uint32_t kTrustedDepth = 16;
// Holds the foreign_publisher fault this long after the last refusal, so that a person watching
// the status or the health table sees it.
constexpr rt::Nanos kForeignHold = rt::kNanosPerSecond;

uint32_t saturated(uint64_t n) noexcept {
  return static_cast<uint32_t>(std::min<uint64_t>(n, std::numeric_limits<uint32_t>::max()));
}

}  // namespace

SafetyNode::SafetyNode(rt::Bus& bus, rt::TaskSpec spec, const safety::SafetyParams& params)
    : rt::Task(std::move(spec)),
      scan_(bus, topics::kBaseScan, rt::QueueKind::latest, kTrustedDepth),
      odom_(bus, topics::kBaseOdom, rt::QueueKind::latest, kTrustedDepth),
      request_(bus, topics::kCommandRequest, rt::QueueKind::latest, kTrustedDepth),
      obstacles_(bus, topics::kObstacles),
      health_(bus, topics::kHealth, rt::QueueKind::queued, 64),
      commands_seen_(bus, topics::kBaseCommand, rt::QueueKind::queued, 64),
      command_pub_(bus, topics::kBaseCommand),
      status_pub_(bus, topics::kSafetyStatus),
      request_owner_(static_cast<rt::Nanos>(params.command_max_age * 1e9)),
      monitor_(params) {
  wake_on(scan_);
  wake_on(request_);
}

void SafetyNode::accept_inputs_from(rt::Origin scan, rt::Origin odometry) noexcept {
  scan_.accept_only(scan);
  odom_.accept_only(odometry);
}

void SafetyNode::step(rt::Nanos now) noexcept {
  if (odom_.update()) monitor_.on_odometry(*odom_.latest());
  if (scan_.update()) monitor_.on_scan(*scan_.latest());
  request_.drain_from([&](const msgs::BaseCommand& r, rt::Origin from) {
    if (request_owner_.admit(from, now)) monitor_.on_request(r);
  });
  if (obstacles_.update()) monitor_.on_obstacles(*obstacles_.latest());
  health_.drain([&](const msgs::ThreadHealth& h) { monitor_.on_health(h); });
  const rt::Origin own = command_pub_.origin();
  commands_seen_.drain_from([&](const msgs::BaseCommand&, rt::Origin from) {
    if (from != own) ++foreign_commands_;
  });

  msgs::BaseCommand command = monitor_.step(now, status_);
  command.header.stamp_ns = now;
  command.source = msgs::CommandSource::safety;
  if (to_base_ != nullptr) to_base_->write(command);
  command_pub_.publish(command);
  note_refusals(now);
  status_.header.stamp_ns = now;
  status_pub_.publish(status_);
}

void SafetyNode::note_refusals(rt::Nanos now) noexcept {
  status_.refused_commands = saturated(foreign_commands_);
  status_.refused_scans = saturated(scan_.refused());
  status_.refused_odometry = saturated(odom_.refused());
  status_.refused_requests = saturated(request_owner_.refused());
  const uint64_t refusals = foreign_commands_ + scan_.refused() + odom_.refused() + request_owner_.refused();
  if (refusals != refusals_reported_) {
    refusals_reported_ = refusals;
    foreign_until_ = now + kForeignHold;
    stats().refused.store(refusals, std::memory_order_relaxed);
  }
  if (now < foreign_until_) status_.active_faults |= safety::reason_bit(msgs::SafetyReason::foreign_publisher);
}

}  // namespace pp::nodes
