// ObstacleNode: one tracker update per validated scan, with the newest pose estimate.
#include "nodes/obstacle_node.hpp"

#include "msgs/topics.hpp"

namespace pp::nodes {

ObstacleNode::ObstacleNode(rt::Bus& bus, rt::TaskSpec spec, const map::Map& map, const sensing::ScanParams& scan_params,
                           const obstacles::TrackerParams& params)
    : rt::Task(std::move(spec)),
      scan_(bus, topics::kSensingScan),
      pose_(bus, topics::kPose),
      pub_(bus, topics::kObstacles),
      interpreter_([&] {
        sensing::ScanParams p = scan_params;
        p.frozen_repeats = 0;  // sensing already refused frozen scans
        return p;
      }()),
      tracker_(std::make_unique<obstacles::ObstacleTracker>(map, params)) {
  wake_on(scan_);
}

void ObstacleNode::step(rt::Nanos) noexcept {
  pose_.update();
  if (!scan_.update()) return;
  const msgs::PoseEstimate* pose = pose_.latest();
  if (pose == nullptr || !pose->converged) return;
  const msgs::LaserScan& scan = *scan_.latest();
  interpreter_.interpret(scan, points_);
  tracker_->update(scan.header.stamp_ns, points_, Pose2{pose->x, pose->y, pose->theta}, out_);
  out_.header.stamp_ns = scan.header.stamp_ns;
  pub_.publish(out_);
}

}  // namespace pp::nodes
