// The fault tests' fixture: one embedded bus per test binary, and a `picopilot drive`-style run of
// a shipped scenario that also records every SafetyStatus and ground-truth sample it publishes
// (drained through RunOptions::on_watch), so a test can ask which reasons the monitor gave and
// when the base stopped.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "msgs/ground_truth.hpp"
#include "msgs/safety_status.hpp"
#include "referee/report.hpp"
#include "rt/bus.hpp"
#include "scenario/scenario.hpp"
#include "system/system.hpp"

namespace pp::test {

struct Observed {
  referee::Report report;
  std::vector<msgs::SafetyStatus> statuses;  // in order; none missed (checked)
  std::vector<msgs::GroundTruth> truth;
  uint32_t faults_seen = 0;   // union of SafetyStatus::active_faults
  uint32_t reasons_seen = 0;  // union of safety::reason_bit(SafetyStatus::reason)

  bool saw(msgs::SafetyReason r) const;  // as an active fault or as the reason
  // Whether fault `r` was active in any status stamped in [t0_s, t1_s).
  bool active_between(msgs::SafetyReason r, double t0_s, double t1_s) const;
  // Stamp (s) of the first status at or after t_s whose command to the base is zero; NaN if none.
  double first_zero_command_after(double t_s) const;
  // Stamp (s) of the first status at or after t_s with fault `r` active; NaN if none.
  double first_fault_after(msgs::SafetyReason r, double t_s) const;
  // Stamp (s) of the first status at or after t_s whose reason is `r`; NaN if none.
  double first_reason_after(msgs::SafetyReason r, double t_s) const;
  // Stamp (s) of the first ground-truth sample at or after t_s with the robot standing still.
  double first_still_after(double t_s) const;
};

// Runs maps/scenarios/<file> with the teleop request, after `edit` (faults, start) on the loaded
// scenario.
Observed run_drive(const std::string& file, const nodes::TeleopCommand& teleop,
                   const std::function<void(scenario::Scenario&)>& edit = {},
                   system::Clocking clocking = system::Clocking::lockstep, const system::Parameters& parameters = {});

scenario::Fault fault(scenario::FaultKind kind, double from_s, double to_s, double magnitude = 0.0);

}  // namespace pp::test
