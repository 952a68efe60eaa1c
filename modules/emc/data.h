// The course's emc framework, picopilot edition: the laser and control-effort samples an emc
// program reads (emc::IO::readLaserData, readControlEffort). Installed as <emc/data.h>; C++11.
#ifndef EMC_DATA_H_
#define EMC_DATA_H_

#include <vector>

namespace emc {

// One laser sweep exactly as the simulated sensor produced it. Beam i points at
// angle_min + i * angle_increment (radians, counter-clockwise from the robot's x axis). A range
// below range_min or above range_max means "no return" (nothing was hit), never an obstacle at
// that distance. timestamp: seconds on the machine's CLOCK_MONOTONIC.
struct LaserData {
  double range_min;
  double range_max;
  double angle_min;
  double angle_max;
  double angle_increment;
  double timestamp;
  std::vector<float> ranges;
};

// What the base is actually asked to do: the safety monitor's output (m/s, m/s, rad/s, robot
// frame), which may be less than the last sendBaseReference. timestamp as for LaserData.
struct ControlEffort {
  double x;
  double y;
  double th;
  double timestamp;
};

}  // namespace emc

#endif  // EMC_DATA_H_
