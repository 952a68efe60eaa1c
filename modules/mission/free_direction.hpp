// Around boxes in the room: of the translation directions the laser can see, the one nearest the
// wanted direction along which a disc round the footprint stays clear of every scan point for as far
// as the robot means to go. Points behind the motion do not count, so moving away from something
// close is always allowed. Plain geometry on one scan; the choice keeps to the side it took last
// time, so the robot does not dither in front of an obstacle.
#pragma once

#include "core/geometry.hpp"
#include "sensing/scan_points.hpp"

namespace pp::mission {

struct FreeDirectionParams {
  double radius = 0.30;    // m: the disc (footprint half-diagonal 0.224 plus margin)
  double lookahead = 0.8;  // m checked ahead at most
};

// Clear distance (m) along the unit robot-frame direction u before the disc meets a scan point.
double clear_distance(const sensing::ScanPoints& scan, Vec2 u, double radius, double limit) noexcept;

class FreeDirection {
 public:
  explicit FreeDirection(const FreeDirectionParams& params = {}) : p_(params) {}
  // `want` is the robot-frame offset to the target. Writes the unit direction to go and returns the
  // distance that is clear along it (0: nothing is clear, do not translate).
  double choose(const sensing::ScanPoints& scan, Vec2 want, Vec2& dir) noexcept;
  const FreeDirectionParams& params() const noexcept { return p_; }

 private:
  FreeDirectionParams p_;
  double side_ = 1.0;
};

}  // namespace pp::mission
