// TeleopNode: requests the command's steps from the first cycle on, then zero (bar injected faults).
#include "nodes/teleop_node.hpp"

#include <limits>

#include "msgs/topics.hpp"

namespace pp::nodes {

TeleopCommand with_controller_faults(TeleopCommand command, const std::vector<scenario::Fault>& faults) {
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

double TeleopCommand::total_s() const noexcept {
  double total = duration_s;
  for (uint32_t i = 0; i < next_count && i < kMaxNext; ++i) total += next[i].duration_s;
  return total;
}

bool TeleopCommand::step_at(double age_s, TeleopStep& out) const noexcept {
  double end = duration_s;
  if (age_s < end) {
    out = {vx, vy, w, duration_s};
    return true;
  }
  for (uint32_t i = 0; i < next_count && i < kMaxNext; ++i) {
    end += next[i].duration_s;
    if (age_s < end) {
      out = next[i];
      return true;
    }
  }
  return false;
}

TeleopNode::TeleopNode(rt::Bus& bus, rt::TaskSpec spec, TeleopCommand command)
    : rt::Task(std::move(spec)), pub_(bus, topics::kCommandRequest), command_(command) {}

void TeleopNode::step(rt::Nanos now) noexcept {
  if (start_ < 0) start_ = now;
  const rt::Nanos age = now - start_;
  TeleopStep now_step;
  done_ = !command_.step_at(rt::to_seconds(age), now_step);
  auto within = [&](double from_s, double to_s) {
    return from_s >= 0.0 && age >= rt::from_seconds(from_s) && age < rt::from_seconds(to_s);
  };
  if (within(command_.stall_from_s, command_.stall_to_s)) return;
  msgs::BaseCommand c{};
  c.header.stamp_ns = now;
  c.source = msgs::CommandSource::teleop;
  if (!done_) {
    c.vx = now_step.vx;
    c.vy = now_step.vy;
    c.w = now_step.w;
    if (within(command_.absurd_from_s, command_.absurd_to_s)) c.vx = command_.absurd_vx;
  }
  pub_.publish(c);
}

}  // namespace pp::nodes
