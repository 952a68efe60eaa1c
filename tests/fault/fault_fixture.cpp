// The fault tests' fixture: the recording of the monitor's status.
#include "fault_fixture.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "../support/shipped_scenario.hpp"
#include "map/map.hpp"
#include "msgs/topics.hpp"
#include "safety/safety_params.hpp"

namespace pp::test {

bool Observed::saw(msgs::SafetyReason r) const { return ((faults_seen | reasons_seen) & safety::reason_bit(r)) != 0; }

bool Observed::active_between(msgs::SafetyReason r, double t0_s, double t1_s) const {
  for (const msgs::SafetyStatus& s : statuses) {
    const double t = rt::to_seconds(s.header.stamp_ns);
    if (t >= t0_s && t < t1_s && (s.active_faults & safety::reason_bit(r)) != 0) return true;
  }
  return false;
}

double Observed::first_zero_command_after(double t_s) const {
  for (const msgs::SafetyStatus& s : statuses) {
    if (rt::to_seconds(s.header.stamp_ns) >= t_s && s.vx == 0.0 && s.vy == 0.0 && s.w == 0.0)
      return rt::to_seconds(s.header.stamp_ns);
  }
  return NAN;
}

double Observed::first_fault_after(msgs::SafetyReason r, double t_s) const {
  for (const msgs::SafetyStatus& s : statuses) {
    if (rt::to_seconds(s.header.stamp_ns) >= t_s && (s.active_faults & safety::reason_bit(r)) != 0)
      return rt::to_seconds(s.header.stamp_ns);
  }
  return NAN;
}

double Observed::first_reason_after(msgs::SafetyReason r, double t_s) const {
  for (const msgs::SafetyStatus& s : statuses) {
    if (rt::to_seconds(s.header.stamp_ns) >= t_s && s.reason == r) return rt::to_seconds(s.header.stamp_ns);
  }
  return NAN;
}

double Observed::first_still_after(double t_s) const {
  for (const msgs::GroundTruth& g : truth) {
    if (rt::to_seconds(g.header.stamp_ns) >= t_s && std::hypot(g.vx, g.vy) < 1e-6 && std::abs(g.w) < 1e-6)
      return rt::to_seconds(g.header.stamp_ns);
  }
  return NAN;
}

Observed run_drive(const std::string& file, const nodes::TeleopCommand& teleop,
                   const std::function<void(scenario::Scenario&)>& edit, system::Clocking clocking,
                   const system::Parameters& parameters) {
  const Loaded run = load_shipped(file, edit);

  Observed seen;
  seen.statuses.reserve(20000);
  seen.truth.reserve(20000);
  rt::Bus& bus = test::bus();
  // Deep enough for 0.1 s of lockstep (the monitor runs at 100 Hz and on every scan and request).
  rt::Subscriber<msgs::SafetyStatus> status(bus, topics::kSafetyStatus, rt::QueueKind::queued, 200);
  rt::Subscriber<msgs::GroundTruth> truth(bus, topics::kGroundTruth, rt::QueueKind::queued, 200);
  auto drain = [&] {
    status.drain([&](const msgs::SafetyStatus& st) {
      seen.statuses.push_back(st);
      seen.faults_seen |= st.active_faults;
      seen.reasons_seen |= safety::reason_bit(st.reason);
    });
    truth.drain([&](const msgs::GroundTruth& g) { seen.truth.push_back(g); });
  };
  system::RunOptions options;
  options.clocking = clocking;
  options.teleop = teleop;
  options.quiet = true;
  options.on_watch = [&](double) { drain(); };
  auto r = system::run_scenario(bus, run.scenario, run.map, parameters, options);
  INFO(r.error());
  REQUIRE(r.ok());
  drain();
  seen.report = *r;
  if (std::getenv("FAULT_TRACE") != nullptr) {  // the status changes, for a person reading
    const msgs::SafetyStatus* last = nullptr;
    for (const msgs::SafetyStatus& st : seen.statuses) {
      if (last == nullptr || st.active_faults != last->active_faults || st.state != last->state ||
          st.reason != last->reason) {
        std::printf("    %.3f s state %d reason %d faults 0x%x vx %.3f clearance %.3f\n",
                    rt::to_seconds(st.header.stamp_ns), static_cast<int>(st.state), static_cast<int>(st.reason),
                    st.active_faults, st.vx, st.min_clearance);
      }
      last = &st;
    }
  }
  CHECK(status.missed() == 0);
  CHECK(!seen.statuses.empty());
  return seen;
}

scenario::Fault fault(scenario::FaultKind kind, double from_s, double to_s, double magnitude) {
  scenario::Fault f;
  f.kind = kind;
  f.from_s = from_s;
  f.to_s = to_s;
  f.magnitude = magnitude;
  return f;
}

}  // namespace pp::test
