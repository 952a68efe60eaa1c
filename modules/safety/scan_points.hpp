// A laser scan turned into obstacle points in the robot frame at the scan's time, with the beam
// validity count the watchdog needs. Buffers are sized once; convert() never allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "safety/footprint_sweep.hpp"

namespace pp::safety {

struct ScanSummary {
  bool well_formed = false;  // count, angles and range limits make sense
  uint32_t beams = 0;
  uint32_t finite = 0;  // beams with a finite reading: a return or a "no return" (0, beyond range)
  uint32_t valid = 0;   // beams that returned an obstacle point
};

class ScanPoints {
 public:
  ScanPoints();

  // Replaces the points with the scan's valid beams: finite, within [range_min, range_max], and not deeper
  // than self_hit_depth inside the footprint (those are the robot itself or a "no return" artefact).
  ScanSummary convert(const msgs::LaserScan& scan, const Footprint& footprint, double self_hit_depth) noexcept;

  const Vec2* data() const noexcept { return points_.data(); }
  std::size_t size() const noexcept { return size_; }
  int64_t stamp_ns() const noexcept { return stamp_ns_; }

 private:
  void update_directions(const msgs::LaserScan& scan) noexcept;

  std::vector<Vec2> points_;
  std::vector<Vec2> directions_;  // unit vector of each beam, recomputed only when the angles change
  double angle_min_ = 0.0;
  double angle_increment_ = 0.0;
  uint32_t direction_count_ = 0;
  std::size_t size_ = 0;
  int64_t stamp_ns_ = 0;
};

}  // namespace pp::safety
