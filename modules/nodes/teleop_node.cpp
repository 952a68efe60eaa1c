// TeleopNode: requests the command from the first cycle for duration_s, then zero.
#include "nodes/teleop_node.hpp"

#include "msgs/topics.hpp"

namespace pp::nodes {

TeleopNode::TeleopNode(rt::Bus& bus, rt::TaskSpec spec, TeleopCommand command)
    : rt::Task(std::move(spec)), pub_(bus, topics::kCommandRequest), command_(command) {}

void TeleopNode::step(rt::Nanos now) noexcept {
  if (start_ < 0) start_ = now;
  done_ = now - start_ >= rt::from_seconds(command_.duration_s);
  msgs::BaseCommand c{};
  c.header.stamp_ns = now;
  c.source = msgs::CommandSource::teleop;
  if (!done_) {
    c.vx = command_.vx;
    c.vy = command_.vy;
    c.w = command_.w;
  }
  pub_.publish(c);
}

}  // namespace pp::nodes
