// The hospital mission on the bus: pose estimate, navigation status, a laser check of the cabinet
// front and the safety state in; the goal (mission/goal), the mission's own turning requests
// (mission/cmd) and the decision events (mission/event) out.
#pragma once

#include "mission/hospital_mission.hpp"
#include "rt/bus.hpp"
#include "rt/task.hpp"
#include "sensing/front_line_check.hpp"
#include "sensing/line_extractor.hpp"
#include "sensing/scan_interpreter.hpp"

namespace pp::nodes {

class HospitalNode final : public rt::Task {
 public:
  HospitalNode(rt::Bus& bus, rt::TaskSpec spec, mission::HospitalMission mission,
               const sensing::ScanParams& scan_params);
  void step(rt::Nanos now) noexcept override;
  const mission::HospitalMission& mission() const noexcept { return mission_; }

 private:
  rt::Subscriber<msgs::PoseEstimate> pose_;
  rt::Subscriber<msgs::NavStatus> nav_;
  rt::Subscriber<msgs::LaserScan> scan_;
  rt::Subscriber<msgs::SafetyStatus> safety_;
  rt::Publisher<msgs::NavGoal> goal_pub_;
  rt::Publisher<msgs::BaseCommand> cmd_pub_;
  rt::Publisher<msgs::MissionEvent> event_pub_;
  mission::HospitalMission mission_;
  sensing::ScanInterpreter interpreter_;
  sensing::LineExtractor lines_;
  sensing::ScanPoints points_{};
  sensing::Lines found_{};
  bool finished_ = false;
};

}  // namespace pp::nodes
