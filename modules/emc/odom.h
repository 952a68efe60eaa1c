// The course's emc framework, picopilot edition: the odometry an emc program reads
// (emc::IO::readOdometryData). Installed as <emc/odom.h>; C++11.
#ifndef EMC_ODOM_H_
#define EMC_ODOM_H_

namespace emc {

// Wheel odometry in its own frame, which starts at (0, 0, 0) wherever the robot starts: x, y in
// metres, a in radians in (-pi, pi]. timestamp: seconds on the machine's CLOCK_MONOTONIC.
struct OdometryData {
  double x;
  double y;
  double a;
  double timestamp;
};

}  // namespace emc

#endif  // EMC_ODOM_H_
