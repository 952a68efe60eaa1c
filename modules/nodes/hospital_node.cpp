// HospitalNode: one decision step per period. The front check looks for a straight line right in
// front of the robot, perpendicular to its heading, within reach: the cabinet's front.
#include "nodes/hospital_node.hpp"

#include "msgs/topics.hpp"

namespace pp::nodes {

HospitalNode::HospitalNode(rt::Bus& bus, rt::TaskSpec spec, mission::HospitalMission mission,
                           const sensing::ScanParams& scan_params)
    : rt::Task(std::move(spec)),
      pose_(bus, topics::kPose),
      nav_(bus, topics::kNavStatus),
      scan_(bus, topics::kSensingScan),
      safety_(bus, topics::kSafetyStatus),
      goal_pub_(bus, topics::kGoal),
      cmd_pub_(bus, topics::kMissionCommand),
      event_pub_(bus, topics::kMissionEvent),
      mission_(std::move(mission)),
      interpreter_([&] {
        sensing::ScanParams p = scan_params;
        p.frozen_repeats = 0;  // sensing already refused frozen scans
        return p;
      }()) {}

void HospitalNode::step(rt::Nanos now) noexcept {
  mission::HospitalInput in;
  in.now_ns = now;
  if (pose_.update() || pose_.latest() != nullptr) {
    in.pose_valid = true;
    in.pose = *pose_.latest();
  }
  if (nav_.update() || nav_.latest() != nullptr) in.nav = *nav_.latest();
  if (safety_.update() || safety_.latest() != nullptr) in.safety = safety_.latest()->state;
  if (scan_.update()) {
    interpreter_.interpret(*scan_.latest(), points_);
    lines_.extract(points_, found_);
  }
  in.front_check = sensing::front_line_check(found_, sensing::FrontLineParams{}).found;

  const mission::HospitalOutput& out = mission_.step(in);
  msgs::NavGoal goal = out.goal;
  goal.header.stamp_ns = now;
  goal_pub_.publish(goal);
  if (out.has_command) {
    msgs::BaseCommand c = out.command;
    c.header.stamp_ns = now;
    c.source = msgs::CommandSource::mission;
    cmd_pub_.publish(c);
  }
  for (const msgs::MissionEvent& e : out.events) {
    msgs::MissionEvent copy = e;
    copy.header.stamp_ns = now;
    event_pub_.publish(copy);
  }
}

}  // namespace pp::nodes
