// Global planning on the bus: keeps the costmap (static map, doors learnt from the laser, obstacles
// with ray-trace clearing and decay) and publishes a path to the mission's goal, replanning when the
// path is blocked, when recovery asks for another route, and every few seconds.
#pragma once

#include <memory>

#include "planning/costmap.hpp"
#include "planning/global_planner.hpp"
#include "planning/relocalization_watch.hpp"
#include "rt/bus.hpp"
#include "rt/task.hpp"

namespace pp::nodes {

struct PlanningNodeConfig {
  double resolution = 0.05;  // m per costmap cell
  double replan_period_s = 3.0;
  planning::CostmapConfig costmap;
  planning::PlannerConfig planner;
};

class PlanningNode final : public rt::Task {
 public:
  PlanningNode(rt::Bus& bus, rt::TaskSpec spec, const map::Map& map, const PlanningNodeConfig& config);
  void step(rt::Nanos now) noexcept override;
  const planning::Costmap& costmap() const noexcept { return *costmap_; }

 private:
  rt::Subscriber<msgs::LaserScan> scan_;
  rt::Subscriber<msgs::PoseEstimate> pose_;
  rt::Subscriber<msgs::NavGoal> goal_;
  rt::Subscriber<msgs::Obstacles> obstacles_;
  rt::Subscriber<msgs::NavStatus> nav_;
  rt::Publisher<msgs::Path> path_pub_;
  PlanningNodeConfig config_;
  std::unique_ptr<planning::Costmap> costmap_;
  std::unique_ptr<planning::GlobalPlanner> planner_;
  std::unique_ptr<msgs::Path> path_;  // 12 KB: not on the thread's stack
  uint64_t planned_goal_ = 0;
  planning::RelocalizationWatch relocalization_;
  double last_plan_s_ = -1e9;
  uint32_t request_seq_ = 0;
};

}  // namespace pp::nodes
