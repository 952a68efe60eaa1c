// The main thread's look at a run, every 100 ms of its time: mission events (printed and sent to
// systemd's status), a stray publisher the safety monitor refused, the robot link's changes,
// progress lines, and whether the run is over (the mission ended, the time limit, an interrupt).
#pragma once

#include <atomic>
#include <cstdint>

#include "msgs/mission_event.hpp"
#include "msgs/safety_status.hpp"
#include "rt/bus.hpp"
#include "system/graph.hpp"

namespace pp::system {

class RunWatch {
 public:
  RunWatch(rt::Bus& bus, const Graph& graph, const scenario::Scenario& scenario, const RunOptions& options,
           const std::atomic<bool>& interrupted);

  // One look at run time t (s); true when the run should stop.
  bool operator()(double t);
  bool succeeded() const { return succeeded_; }

 private:
  const Graph& graph_;
  const RunOptions& options_;
  const std::atomic<bool>& interrupted_;
  rt::Subscriber<msgs::MissionEvent> events_;
  rt::Subscriber<msgs::SafetyStatus> safety_status_;
  double limit_s_;
  bool over_ = false;
  bool succeeded_ = false;
  ros_link::LinkState link_ = ros_link::LinkState::waiting;
  double next_progress_;
  uint64_t refusals_told_ = 0;
  double refusals_told_t_ = -1e9;
};

}  // namespace pp::system
