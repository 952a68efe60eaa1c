// The world model on the bus: scan points the map does not explain become tracked obstacles
// (world/obstacles). Published only while localization has converged: before that the map frame
// is unknown, and a stale Obstacles topic makes the safety monitor assume someone is near.
#pragma once

#include <memory>

#include "obstacles/obstacle_tracker.hpp"
#include "rt/bus.hpp"
#include "rt/task.hpp"
#include "sensing/scan_interpreter.hpp"

namespace pp::nodes {

class ObstacleNode final : public rt::Task {
 public:
  ObstacleNode(rt::Bus& bus, rt::TaskSpec spec, const map::Map& map, const sensing::ScanParams& scan_params,
               const obstacles::TrackerParams& params);
  void step(rt::Nanos now) noexcept override;
  // The tracker's belief of door `i` (for planning's door layer).
  const obstacles::ObstacleTracker& tracker() const noexcept { return *tracker_; }

 private:
  rt::Subscriber<msgs::LaserScan> scan_;
  rt::Subscriber<msgs::PoseEstimate> pose_;
  rt::Publisher<msgs::Obstacles> pub_;
  sensing::ScanInterpreter interpreter_;
  sensing::ScanPoints points_{};
  std::unique_ptr<obstacles::ObstacleTracker> tracker_;
  msgs::Obstacles out_{};
};

}  // namespace pp::nodes
