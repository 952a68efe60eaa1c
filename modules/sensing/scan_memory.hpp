// Remembered laser returns (map frame) so the robot knows what is behind it, where the laser is
// blind. Each scan adds its returns (deduplicated on a small grid) and removes remembered points it
// contradicts: a point whose bearing the laser now sees past (a beam reached farther) is gone, the
// exact free-space test a cell costmap cannot do for surfaces seen at grazing angles. Points out of
// view fade after max_age_s. A return where an earlier scan (moving_check_s or more before) saw
// through is something that moved there (a person walking): it fades after moving_max_age_s, so a
// person who walked past the robot into its blind side does not stay there as a wall. Something that
// stops in view is seen still by the next check and kept as long as the rest. Fixed capacity; no
// allocation after construction.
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
  // Moving returns: off while moving_max_age_s >= max_age_s. A return is moving when the beams
  // around its bearing in one of two reference scans, taken moving_check_s apart, all reached
  // moving_margin farther (or returned nothing). In 2 s a person walking at 0.2 m/s (the tracker's
  // dynamic_speed) is 0.4 m on; 1 s and 4 s did as well in the crowded hospital.
  double moving_max_age_s = 2.0;
  double moving_check_s = 0.5;
  double moving_margin = 0.10;  // m: more than a wall's range changes between neighbouring beams
};

class ScanMemory {
 public:
  explicit ScanMemory(const ScanMemoryConfig& config = {});

  // laser_pose: the laser (base centre) in the map frame when the scan was taken.
  void update(const Pose2& laser_pose, const msgs::LaserScan& scan, double now_s) noexcept;
  void clear() noexcept { count_ = 0; }
  uint32_t size() const noexcept { return count_; }
  uint32_t moving() const noexcept;                            // how many of the points are moving returns
  const Vec2* points() const noexcept { return pts_.data(); }  // map frame

  // Appends the remembered points in the blind sector of the robot at `pose` (robot frame).
  uint32_t append_blind(const Pose2& pose, const BlindSector& sector, Vec2* out, uint32_t* count,
                        uint32_t max) const noexcept;

 private:
  struct Reference {
    msgs::LaserScan scan;
    Pose2 pose;
    double stamp = 0.0;
    bool valid = false;
  };
  uint32_t slot_of(Vec2 p) const noexcept;
  bool moving_enabled() const noexcept { return config_.moving_max_age_s < config_.max_age_s; }
  // True when the reference's beams around p's bearing all reached past p.
  bool seen_through(const Reference& ref, Vec2 p) const noexcept;
  void take_reference(const Pose2& pose, const msgs::LaserScan& scan, double now_s) noexcept;

  ScanMemoryConfig config_;
  uint32_t count_ = 0;
  std::vector<Vec2> pts_;
  std::vector<double> stamps_;
  std::vector<uint8_t> moving_;        // 1: a moving return
  std::vector<Reference> references_;  // two when moving returns are on
  uint32_t newest_reference_ = 0;
  std::vector<int32_t> table_;       // open addressing: point index or -1
  std::vector<uint32_t> table_gen_;  // == gen_: slot valid in this update
  uint32_t gen_ = 0;
  uint32_t mask_ = 0;
};

}  // namespace pp::sensing
