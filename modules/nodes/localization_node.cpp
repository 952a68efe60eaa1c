// LocalizationNode: odometry first, then the scan of the same instant, as the Localizer asks.
#include "nodes/localization_node.hpp"

#include "msgs/topics.hpp"
#include "obstacles/dynamic_mask.hpp"

namespace pp::nodes {

LocalizationNode::LocalizationNode(rt::Bus& bus, rt::TaskSpec spec, const map::Map& map,
                                   const localization::LocalizationParams& params)
    : rt::Task(std::move(spec)),
      odom_(bus, topics::kSensingOdom),
      scan_(bus, topics::kSensingScan),
      obstacles_(bus, topics::kObstacles),
      pose_pub_(bus, topics::kPose),
      mask_margin_(params.mask_margin),
      laser_offset_(params.laser_offset),
      localizer_(std::make_unique<localization::Localizer>(map, params)),
      masked_(std::make_unique<msgs::LaserScan>()) {
  wake_on(odom_);
  wake_on(scan_);
}

void LocalizationNode::step(rt::Nanos) noexcept {
  const bool new_odom = odom_.update();
  if (new_odom) localizer_->on_odometry(*odom_.latest());
  const bool new_scan = scan_.update();
  obstacles_.update();
  if (new_scan) {
    // The people the tracker follows are masked once the pose is trusted (the tracker only runs then).
    const msgs::Obstacles* people = obstacles_.latest();
    const localization::Estimate e = localizer_->estimate();
    if (people != nullptr && people->count > 0 && e.converged) {
      *masked_ = *scan_.latest();
      obstacles::mask_dynamic_beams(compose(e.pose, laser_offset_), *people, mask_margin_, *masked_);
      localizer_->on_scan(*masked_);
    } else {
      localizer_->on_scan(*scan_.latest());
    }
  }
  if (!new_odom && !new_scan) return;
  msgs::Header header;
  header.stamp_ns = new_odom ? odom_.latest()->header.stamp_ns : scan_.latest()->header.stamp_ns;
  msgs::PoseEstimate out = localization::to_message(localizer_->estimate(), header);
  pose_pub_.publish(out);
}

}  // namespace pp::nodes
