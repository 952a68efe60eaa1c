// The exit corridor's side walls as seen in one scan, relative to a believed centre line: used to
// keep the robot on the corridor's centre line and to notice where the walls end (open far end).
#pragma once

#include "core/geometry.hpp"
#include "sensing/scan_points.hpp"

namespace pp::mission {

// Corridor frame: origin at the entrance's middle, x (s) along the corridor, y (t) to the left.
struct CorridorWindow {
  double half_width = 0.5;  // m, believed
  double band = 0.25;       // m: points within this of a believed wall line count as that wall
  double s_min = 0.10;      // m: only points this far into the corridor (not the room's wall)
  double s_max = 2.0;
  double s_ref = 0.0;  // where to evaluate the wall offsets (normally the robot's s)
};

struct CorridorFit {
  int left_points = 0;
  int right_points = 0;
  double left_offset = 0.0;   // t of the left wall at s_ref (corridor frame)
  double right_offset = 0.0;  // t of the right wall at s_ref
  double left_slope = 0.0;    // dt/ds
  double right_slope = 0.0;
  bool left() const noexcept { return left_points >= kMinPoints; }
  bool right() const noexcept { return right_points >= kMinPoints; }
  static constexpr int kMinPoints = 5;
};

// `corridor` is the corridor frame expressed in the robot frame.
CorridorFit fit_corridor(const sensing::ScanPoints& scan, const Pose2& corridor, const CorridorWindow& window) noexcept;

}  // namespace pp::mission
