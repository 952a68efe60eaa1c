// EscapeNode: one mission step per validated scan (woken by it) once a scan and odometry exist, and
// one per period when no scan comes (the period is a deadline fallback); after the mission ends it
// keeps requesting zero so the safety monitor's command watchdog stays quiet.
#include "nodes/escape_node.hpp"

#include "msgs/topics.hpp"

namespace pp::nodes {

EscapeNode::EscapeNode(rt::Bus& bus, rt::TaskSpec spec, const mission::EscapeConfig& config)
    : rt::Task(std::move(spec)),
      scan_(bus, topics::kSensingScan),
      odom_(bus, topics::kSensingOdom),
      command_pub_(bus, topics::kCommandRequest),
      event_pub_(bus, topics::kMissionEvent),
      mission_(config) {
  wake_on(scan_);
  period_as_fallback();
}

void EscapeNode::step(rt::Nanos now) noexcept {
  scan_.update();
  odom_.update();
  msgs::BaseCommand command{};
  command.source = msgs::CommandSource::mission;
  if (scan_.latest() != nullptr && odom_.latest() != nullptr && !finished_) {
    const mission::EscapeOutput& out = mission_.step(now, *scan_.latest(), *odom_.latest());
    for (const msgs::MissionEvent& e : out.events) {
      msgs::MissionEvent copy = e;
      copy.header.stamp_ns = now;
      event_pub_.publish(copy);
    }
    command = out.command;
    finished_ = out.status != mission::MissionStatus::running;
    if (finished_) command.vx = command.vy = command.w = 0.0;
  }
  command.header.stamp_ns = now;
  command_pub_.publish(command);
}

}  // namespace pp::nodes
