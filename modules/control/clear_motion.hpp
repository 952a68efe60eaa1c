// Whether a small motion from where the robot stands keeps the body clear of the laser points (robot
// frame): a pose, a turn in place, a straight move. The checks the recovery ladder and the mission's
// turns share, so what one of them finds clear the other does too. A point already closer than
// stop_clearance may not come closer; points inside the body are not real and are ignored.
#pragma once

#include <cstdint>

#include "control/footprint.hpp"
#include "core/geometry.hpp"

namespace pp::control {

// rad of a turn in place that must be clear before it is started or carried on, each cycle.
constexpr double kTurnLook = 0.3;

struct ClearMotion {
  Footprint footprint;
  double stop_clearance = 0.06;  // m
  const Vec2* points = nullptr;
  uint32_t point_count = 0;

  // The body at `pose` (robot frame) keeps stop_clearance, or what it has now if less.
  bool pose_clear(const Pose2& pose) const noexcept;
  // Turning in place by up to `look` rad in the direction's sign, checked every 0.05 rad.
  bool rotation_clear(double direction, double look) const noexcept;
  // Moving `distance` m along the unit vector dir, checked every 5 mm.
  bool straight_clear(Vec2 dir, double distance) const noexcept;
  // The point nearest the body (front_only: within 0.8 rad of ahead); false when there is none.
  bool nearest_point(bool front_only, Vec2* nearest) const noexcept;
};

}  // namespace pp::control
