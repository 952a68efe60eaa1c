// Remembered laser returns (map frame) so the robot knows what is behind it, where the laser is
// blind. Each scan adds its returns (deduplicated on a small grid) and removes remembered points it
// contradicts: a point whose bearing the laser now sees past (a beam reached farther) is gone, the
// exact free-space test a cell costmap cannot do for surfaces seen at grazing angles. Points out of
// view fade after max_age_s. Fixed capacity; no allocation after construction.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "sensing/blind_points.hpp"

namespace pp::sensing {

struct ScanMemoryConfig {
  uint32_t capacity = 4096;  // points
  double cell = 0.02;        // m: one point per cell of this size
  double radius = 3.0;       // m: points farther from the robot are dropped
  double max_age_s = 60.0;
  double free_margin = 0.04;  // m: a beam reaching this much farther than a point passed it
};

class ScanMemory {
 public:
  explicit ScanMemory(const ScanMemoryConfig& config = {});

  // laser_pose: the laser (base centre) in the map frame when the scan was taken.
  void update(const Pose2& laser_pose, const msgs::LaserScan& scan, double now_s) noexcept;
  void clear() noexcept { count_ = 0; }
  uint32_t size() const noexcept { return count_; }
  const Vec2* points() const noexcept { return pts_.data(); }  // map frame

  // Appends the remembered points in the blind sector of the robot at `pose` (robot frame).
  uint32_t append_blind(const Pose2& pose, const BlindSector& sector, Vec2* out, uint32_t* count,
                        uint32_t max) const noexcept;

 private:
  uint32_t slot_of(Vec2 p) const noexcept;

  ScanMemoryConfig config_;
  uint32_t count_ = 0;
  std::vector<Vec2> pts_;
  std::vector<double> stamps_;
  std::vector<int32_t> table_;       // open addressing: point index or -1
  std::vector<uint32_t> table_gen_;  // == gen_: slot valid in this update
  uint32_t gen_ = 0;
  uint32_t mask_ = 0;
};

}  // namespace pp::sensing
