// One laser range finder sweep, as the base (simulator or robot driver) delivers it.
// Beam i points at angle_min + i * angle_increment (robot frame, counter-clockwise).
// A range below range_min or above range_max (or NaN/inf) means "no return", never "obstacle at 0".
#pragma once

#include "core/robot.hpp"
#include "msgs/header.hpp"

namespace pp::msgs {

struct LaserScan {
  static constexpr uint32_t kMaxBeams = 1024;
  Header header;
  double angle_min = 0.0;
  double angle_increment = 0.0;
  float range_min = 0.0f;
  float range_max = 0.0f;
  uint32_t count = 0;
  float ranges[kMaxBeams] = {};
};

// PICO's laser (core/robot.hpp): beam count, angles and range limits; the ranges stay as they are.
inline void set_pico_geometry(LaserScan& s) noexcept {
  s.angle_min = robot::kLaserAngleMin;
  s.angle_increment = robot::kLaserAngleIncrement;
  s.range_min = static_cast<float>(robot::kLaserRangeMin);
  s.range_max = static_cast<float>(robot::kLaserRangeMax);
  s.count = robot::kLaserBeams;
}

}  // namespace pp::msgs
