// PlanningNode: the costmap follows the laser only while the pose is trusted (converged), and
// forgets what it learned when the estimate is replaced (relocalization_watch.hpp); plans go from
// the believed pose to the goal. A goal inside the inflation is planned to its approach point.
#include "nodes/planning_node.hpp"

#include "msgs/topics.hpp"
#include "planning/path_check.hpp"
#include "planning/route_block.hpp"

namespace pp::nodes {

PlanningNode::PlanningNode(rt::Bus& bus, rt::TaskSpec spec, const map::Map& map, const PlanningNodeConfig& config)
    : rt::Task(std::move(spec)),
      scan_(bus, topics::kSensingScan),
      pose_(bus, topics::kPose),
      goal_(bus, topics::kGoal),
      obstacles_(bus, topics::kObstacles),
      nav_(bus, topics::kNavStatus),
      path_pub_(bus, topics::kPath),
      config_(config),
      costmap_(std::make_unique<planning::Costmap>(map::rasterize(map, config.resolution, 0.5, false), config.costmap)),
      path_(std::make_unique<msgs::Path>()) {
  for (int d = 0; d < static_cast<int>(map.doors.size()); ++d) {
    costmap_->add_door(map::door_segments(map, d));
  }
  costmap_->update(0.0);
  planner_ = std::make_unique<planning::GlobalPlanner>(costmap_->spec(), config.planner);
  wake_on(goal_);
}

void PlanningNode::step(rt::Nanos now) noexcept {
  const double t = rt::to_seconds(now);
  pose_.update();
  goal_.update();
  const msgs::PoseEstimate* pose = pose_.latest();
  if (pose == nullptr) return;
  const Pose2 robot{pose->x, pose->y, pose->theta};
  if (relocalization_.relocalized(robot, pose->converged)) {
    // Scans marked under the old estimate lie at the wrong place: forget them and plan anew.
    costmap_->clear_obstacles();
    last_plan_s_ = -1e9;
  }
  if (!pose->converged) return;
  // The tracks first: the scan's endpoints on people are left out of the layer by them.
  const bool new_obstacles = obstacles_.update();
  if (scan_.update()) costmap_->mark_scan(robot, *scan_.latest(), t, obstacles_.latest());
  if (new_obstacles) costmap_->mark_obstacles(*obstacles_.latest(), t);

  bool alternative = false;
  if (nav_.update()) {
    const msgs::NavStatus& s = *nav_.latest();
    if (s.request_seq != request_seq_) {
      request_seq_ = s.request_seq;
      if (s.clear_obstacles) costmap_->clear_obstacles();
      if (s.request_alternative) {
        planning::block_route_at(*costmap_, Vec2{s.block_x, s.block_y}, t);
        alternative = true;
      }
    }
  }
  costmap_->update(t);

  const msgs::NavGoal* goal = goal_.latest();
  if (goal == nullptr || !goal->active) return;
  const bool new_goal = goal->id != planned_goal_;
  // Only what lies ahead matters: check from the path pose nearest the robot on.
  uint32_t from = 0;
  double nearest = 1e300;
  for (uint32_t i = 0; i < path_->count; ++i) {
    const double d = norm(position(path_->poses[i]) - position(robot));
    if (d < nearest) {
      nearest = d;
      from = i;
    }
  }
  const bool blocked = path_->count == 0 || planning::path_blocked(*path_, *costmap_, from);
  if (!new_goal && !blocked && !alternative && t - last_plan_s_ < config_.replan_period_s) return;

  const Pose2 target{goal->x, goal->y, goal->theta};
  planning::PlanResult r = planner_->plan(*costmap_, robot, target, *path_);
  const auto planned = [](const planning::PlanResult& p) {
    return p.status == planning::PlanStatus::ok || p.status == planning::PlanStatus::approach;
  };
  if (!planned(r) && costmap_->reopen_doors() > 0) {
    // No route with the closed doors: the way is through one of them (a person stood in it, or the
    // recovery guessed it blocked), so go and look rather than hold still waiting for a route (in
    // the hallway, in the people's lane: hospital_crowd seed 8 waited 400 s for cabinet 4's door).
    costmap_->update(t);
    r = planner_->plan(*costmap_, robot, target, *path_);
  }
  if (!planned(r)) path_->count = 0;
  path_->goal_id = goal->id;
  path_->header.stamp_ns = now;
  path_pub_.publish(*path_);
  planned_goal_ = goal->id;
  last_plan_s_ = t;
}

}  // namespace pp::nodes
