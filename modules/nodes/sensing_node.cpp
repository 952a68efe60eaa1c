// SensingNode: raw base data in, validated data out. Odometry is passed on as the interpreter's
// clean pose, so a jump the interpreter refused never reaches localization.
#include "nodes/sensing_node.hpp"

#include "msgs/topics.hpp"

namespace pp::nodes {

SensingNode::SensingNode(rt::Bus& bus, rt::TaskSpec spec, const sensing::ScanParams& scan_params,
                         const sensing::OdometryParams& odom_params)
    : rt::Task(std::move(spec)),
      raw_scan_(bus, topics::kBaseScan),
      raw_odom_(bus, topics::kBaseOdom),
      scan_pub_(bus, topics::kSensingScan),
      odom_pub_(bus, topics::kSensingOdom),
      scans_(scan_params),
      odometry_(odom_params) {
  wake_on(raw_scan_);
  wake_on(raw_odom_);
}

void SensingNode::step(rt::Nanos) noexcept {
  if (raw_odom_.update()) {
    const msgs::Odometry& in = *raw_odom_.latest();
    const sensing::OdometryStep s = odometry_.update(in);
    if (s.integrated() || s.status == sensing::OdometryStatus::kFirst) {
      msgs::Odometry out = in;
      out.x = s.clean.x;
      out.y = s.clean.y;
      out.theta = s.clean.theta;
      odom_pub_.publish(out);
    }
  }
  if (raw_scan_.update()) {
    const msgs::LaserScan& in = *raw_scan_.latest();
    if (scans_.interpret(in, points_).good) {
      scan_pub_.publish_in_place([&](msgs::LaserScan& out) { out = in; });
    }
  }
}

}  // namespace pp::nodes
