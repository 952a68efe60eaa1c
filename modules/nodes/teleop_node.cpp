// TeleopNode: requests the command from the first cycle for duration_s, then zero (bar injected faults).
#include "nodes/teleop_node.hpp"

#include <limits>

#include "msgs/topics.hpp"

namespace pp::nodes {

TeleopCommand with_controller_faults(TeleopCommand command,
                                     const std::vector<scenario::Fault>& faults) {
  for (const scenario::Fault& f : faults) {
    if (f.kind == scenario::FaultKind::controller_stall) {
      command.stall_from_s = f.from_s;
      command.stall_to_s = f.to_s;
    } else if (f.kind == scenario::FaultKind::absurd_command) {
      command.absurd_from_s = f.from_s;
      command.absurd_to_s = f.to_s;
      command.absurd_vx = f.magnitude != 0.0 ? f.magnitude : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return command;
}

TeleopNode::TeleopNode(rt::Bus& bus, rt::TaskSpec spec, TeleopCommand command)
    : rt::Task(std::move(spec)), pub_(bus, topics::kCommandRequest), command_(command) {}

void TeleopNode::step(rt::Nanos now) noexcept {
  if (start_ < 0) start_ = now;
  const rt::Nanos age = now - start_;
  done_ = age >= rt::from_seconds(command_.duration_s);
  auto within = [&](double from_s, double to_s) {
    return from_s >= 0.0 && age >= rt::from_seconds(from_s) && age < rt::from_seconds(to_s);
  };
  if (within(command_.stall_from_s, command_.stall_to_s)) return;
  msgs::BaseCommand c{};
  c.header.stamp_ns = now;
  c.source = msgs::CommandSource::teleop;
  if (!done_) {
    c.vx = command_.vx;
    c.vy = command_.vy;
    c.w = command_.w;
    if (within(command_.absurd_from_s, command_.absurd_to_s)) c.vx = command_.absurd_vx;
  }
  pub_.publish(c);
}

}  // namespace pp::nodes
