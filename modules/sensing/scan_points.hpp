// The valid beams of one laser scan as Cartesian points in the robot frame, in beam order.
// Fixed capacity so the sensing step can fill it without allocating.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "msgs/laser_scan.hpp"

namespace pp::sensing {

// What one beam's reading means; only kValid beams become points.
enum class BeamClass : uint8_t { kValid, kBelowMin, kAboveMax, kNan, kInf };

struct ScanPoint {
  Vec2 p;              // robot frame (m)
  double range = 0.0;  // m, as measured
  double angle = 0.0;  // beam angle in the sensor frame (rad)
  uint32_t beam = 0;   // index into the scan's ranges
};

struct ScanPoints {
  static constexpr uint32_t kCapacity = msgs::LaserScan::kMaxBeams;
  int64_t stamp_ns = 0;
  uint32_t beams = 0;  // beams in the scan (entries of beam_class that are meaningful)
  uint32_t count = 0;  // valid points in items
  ScanPoint items[kCapacity] = {};
  BeamClass beam_class[kCapacity] = {};  // per beam, indexed by beam
};

}  // namespace pp::sensing
