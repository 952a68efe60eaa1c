// The escape room on the bus: validated scan and odometry in, velocity requests out (control/cmd,
// to the safety monitor) and mission events. No map and no localization: the laser alone.
#pragma once

#include "mission/escape_mission.hpp"
#include "rt/bus.hpp"
#include "rt/task.hpp"

namespace pp::nodes {

class EscapeNode final : public rt::Task {
 public:
  EscapeNode(rt::Bus& bus, rt::TaskSpec spec, const mission::EscapeConfig& config);
  void step(rt::Nanos now) noexcept override;
  const mission::EscapeMission& mission() const noexcept { return mission_; }

 private:
  rt::Subscriber<msgs::LaserScan> scan_;
  rt::Subscriber<msgs::Odometry> odom_;
  rt::Publisher<msgs::BaseCommand> command_pub_;
  rt::Publisher<msgs::MissionEvent> event_pub_;
  mission::EscapeMission mission_;
  bool finished_ = false;
};

}  // namespace pp::nodes
