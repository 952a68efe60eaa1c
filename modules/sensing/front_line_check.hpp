// Is there a line straight ahead, perpendicular to the robot's x axis? The hospital mission uses it
// to confirm the robot faces a cabinet front; exit alignment can use it for the wall it drives at.
#pragma once

#include <cstdint>

#include "sensing/lines.hpp"

namespace pp::sensing {

struct FrontLineParams {
  double max_distance = 0.6;     // m along the x axis from the robot centre
  double angle_tolerance = 0.1;  // rad between the line's normal and the x axis
  // The line must reach at least this far to each side of the x axis (m), so that the robot
  // squarely faces it and not just its end.
  double min_half_width = 0.0;
};

struct FrontLine {
  bool found = false;
  int index = -1;            // into Lines::items
  double distance = 0.0;     // m from the robot centre to the line along x
  double angle_error = 0.0;  // rad: the line's normal minus the x axis (positive: normal turned left)
};

// The nearest line that crosses the robot's x axis ahead within max_distance, with its normal within
// angle_tolerance of the x axis and extending min_half_width to both sides of the axis.
FrontLine front_line_check(const Lines& lines, const FrontLineParams& params) noexcept;
// Convenience form.
FrontLine front_line_check(const Lines& lines, double max_distance, double angle_tolerance,
                           double min_half_width = 0.0) noexcept;

}  // namespace pp::sensing
