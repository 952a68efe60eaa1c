// Teleoperation: a velocity request on the normal command path (control/cmd -> safety -> base), held
// constant for a given time (or a short sequence of such steps), then zero. Used by `picopilot drive`
// and the safety tests.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rt/bus.hpp"
#include "rt/task.hpp"
#include "scenario/scenario.hpp"

namespace pp::nodes {

// One constant request of a sequence.
struct TeleopStep {
  double vx = 0.0;
  double vy = 0.0;
  double w = 0.0;
  double duration_s = 0.0;
};

struct TeleopCommand {
  static constexpr std::size_t kMaxNext = 15;
  double vx = 0.0;
  double vy = 0.0;
  double w = 0.0;
  double duration_s = 0.0;  // after this, the next steps in turn, then zero
  // Injected faults for the fault tests (seconds from the first cycle, windows [from, to)):
  // a stalled controller publishes nothing; an absurd one requests vx = absurd_vx (NaN, 50 m/s).
  double stall_from_s = -1.0;
  double stall_to_s = -1.0;
  double absurd_from_s = -1.0;
  double absurd_to_s = -1.0;
  double absurd_vx = 0.0;
  std::array<TeleopStep, kMaxNext> next{};
  uint32_t next_count = 0;

  double total_s() const noexcept;  // duration_s and the next steps' durations
  // The step requested at `age` seconds from the first cycle; false once the sequence is over.
  bool step_at(double age_s, TeleopStep& out) const noexcept;
};

// The command with the scenario's controller faults, which the simulator cannot inject, as its
// fault windows: controller_stall [from_s, to_s) stops publishing; absurd_command [from_s, to_s)
// requests vx = magnitude, or NaN when the magnitude is 0. The last fault of a kind wins.
TeleopCommand with_controller_faults(TeleopCommand command, const std::vector<scenario::Fault>& faults);

class TeleopNode final : public rt::Task {
 public:
  TeleopNode(rt::Bus& bus, rt::TaskSpec spec, TeleopCommand command);
  void step(rt::Nanos now) noexcept override;
  // True once the sequence is over.
  bool done() const noexcept { return done_; }

 private:
  rt::Publisher<msgs::BaseCommand> pub_;
  TeleopCommand command_;
  rt::Nanos start_ = -1;
  bool done_ = false;
};

}  // namespace pp::nodes
