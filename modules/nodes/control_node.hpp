// Control on the bus: follows the planned path to the goal with the local planner, runs the
// recovery ladder, and sends every request to the safety monitor (control/cmd). While the mission
// turns the robot itself (mission/cmd), that request is passed on instead.
#pragma once

#include <memory>
#include <vector>

#include "control/local_planner.hpp"
#include "control/recovery_supervisor.hpp"
#include "control/room_to_turn.hpp"
#include "map/map.hpp"
#include "rt/bus.hpp"
#include "rt/task.hpp"
#include "sensing/scan_memory.hpp"

namespace pp::nodes {

struct ControlNodeConfig {
  control::LocalPlannerConfig local;
  control::RecoveryConfig recovery;
  double mission_command_max_age_s = 0.3;  // a mission request older than this is over
  // The memory of the blind side leaves out returns this far beyond a moving person's half-diagonal
  // (m): wider than the localization's mask, as what the tracker's box misses of a person (its
  // fringe, a lagging box) stays behind the robot as a lone point it cannot turn beside (crowd seed
  // 15 stood 40 s in mid-hallway at 0.1 m); walls come from the map, and a box is remembered from
  // the scans without a person beside it.
  double people_margin = 0.3;
  double people_speed = 0.0;  // the tracker's dynamic_speed: a slower person is remembered like a box
};

class ControlNode final : public rt::Task {
 public:
  ControlNode(rt::Bus& bus, rt::TaskSpec spec, const map::Map& map, const ControlNodeConfig& config);
  void step(rt::Nanos now) noexcept override;

 private:
  void publish(rt::Nanos now, const control::Twist& cmd, msgs::CommandSource source) noexcept;
  // Fills points_ (robot frame): the scan's returns, and in the blind sector behind the robot the
  // map's walls and the remembered returns (the memory takes the scan first). Returns the count.
  uint32_t gather_points(const Pose2& robot, const msgs::LaserScan& scan, double now_s) noexcept;

  rt::Subscriber<msgs::PoseEstimate> pose_;
  rt::Subscriber<msgs::Path> path_;
  rt::Subscriber<msgs::NavGoal> goal_;
  rt::Subscriber<msgs::LaserScan> scan_;
  rt::Subscriber<msgs::Obstacles> obstacles_;
  rt::Subscriber<msgs::BaseCommand> mission_cmd_;
  rt::Publisher<msgs::BaseCommand> cmd_pub_;
  rt::Publisher<msgs::NavStatus> status_pub_;
  ControlNodeConfig config_;
  std::vector<Segment> statics_;  // the map's walls stand in for the laser's blind sector
  std::unique_ptr<control::LocalPlanner> local_;
  std::unique_ptr<control::RecoverySupervisor> recovery_;
  std::unique_ptr<sensing::ScanMemory> memory_;  // what the laser saw behind the robot
  std::unique_ptr<msgs::LaserScan> masked_;      // the scan without the people, for the memory
  control::RoomToTurnConfig room_;               // the step that makes room for a turn: the recovery's back-off
  uint64_t remembered_seq_ = 0;
  std::vector<Vec2> points_;
  control::Twist velocity_;  // the last request sent
  uint64_t goal_id_ = 0;
  uint64_t path_seq_ = 0;
  uint32_t path_count_ = 0;
  msgs::NavStatus status_{};
  rt::Nanos last_step_ = 0;
};

}  // namespace pp::nodes
