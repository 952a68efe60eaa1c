// Localization on the bus: validated odometry and scans in, the pose estimate out at the odometry
// rate (localization/pose), with the honest `converged` flag the mission waits for.
#pragma once

#include <memory>

#include "localization/localizer.hpp"
#include "rt/bus.hpp"
#include "rt/task.hpp"

namespace pp::nodes {

class LocalizationNode final : public rt::Task {
 public:
  LocalizationNode(rt::Bus& bus, rt::TaskSpec spec, const map::Map& map,
                   const localization::LocalizationParams& params);
  void step(rt::Nanos now) noexcept override;
  const localization::Localizer& localizer() const noexcept { return *localizer_; }

 private:
  rt::Subscriber<msgs::Odometry> odom_;
  rt::Subscriber<msgs::LaserScan> scan_;
  rt::Subscriber<msgs::Obstacles> obstacles_;
  rt::Publisher<msgs::PoseEstimate> pose_pub_;
  double mask_margin_;
  Pose2 laser_offset_;
  std::unique_ptr<localization::Localizer> localizer_;  // large: on the heap, built at start-up
  std::unique_ptr<msgs::LaserScan> masked_;             // the scan with the people's beams masked
};

}  // namespace pp::nodes
