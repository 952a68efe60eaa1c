// LocalizationNode: odometry first, then the scan of the same instant, as the Localizer asks.
#include "nodes/localization_node.hpp"

#include "msgs/topics.hpp"

namespace pp::nodes {

LocalizationNode::LocalizationNode(rt::Bus& bus, rt::TaskSpec spec, const map::Map& map,
                                   const localization::LocalizationParams& params)
    : rt::Task(std::move(spec)),
      odom_(bus, topics::kSensingOdom),
      scan_(bus, topics::kSensingScan),
      pose_pub_(bus, topics::kPose),
      localizer_(std::make_unique<localization::Localizer>(map, params)) {
  wake_on(odom_);
  wake_on(scan_);
}

void LocalizationNode::step(rt::Nanos) noexcept {
  const bool new_odom = odom_.update();
  if (new_odom) localizer_->on_odometry(*odom_.latest());
  const bool new_scan = scan_.update();
  if (new_scan) localizer_->on_scan(*scan_.latest());
  if (!new_odom && !new_scan) return;
  msgs::Header header;
  header.stamp_ns = new_odom ? odom_.latest()->header.stamp_ns : scan_.latest()->header.stamp_ns;
  msgs::PoseEstimate out = localization::to_message(localizer_->estimate(), header);
  pose_pub_.publish(out);
}

}  // namespace pp::nodes
