// The course's emc framework, picopilot edition: emc::IO, an emc program's one connection to the
// robot, here the simulated PICO of `picopilot sim SCENARIO.yaml` on picopilot's bus. Base
// references go to picopilot's safety monitor like any controller's, so the limits (0.5 m/s,
// 1.2 rad/s) and the 5 cm stop hold. Installed as <emc/io.h>; C++11. Link: emc-framework.
#ifndef EMC_IO_H_
#define EMC_IO_H_

#include <string>

#include "emc/api.h"
#include "emc/data.h"
#include "emc/odom.h"

namespace emc {

class Communication;

class EMC_FRAMEWORK_API IO {
 public:
  // Connects to the running simulator (waiting for it if none runs yet; Ctrl-C gives up).
  // comm: leave 0; there is one connection per program and IO makes it.
  IO(Communication* comm = 0);
  // Stops the robot and tells the simulator the program has ended (the run then ends).
  ~IO();

  // Each returns true only when a new sample arrived since the previous call (and fills it);
  // false leaves the argument untouched. readControlEffort zeroes it while no command was seen.
  bool readLaserData(LaserData& scan);
  bool readOdometryData(OdometryData& odom);
  bool readControlEffort(ControlEffort& effort);

  // Robot frame: vx forward, vy left (m/s), va counter-clockwise (rad/s). As on the course
  // simulator the last reference is kept until a new one comes, as long as the program keeps
  // calling IO (any method) at least once a second; otherwise the safety monitor stops the robot.
  void sendBaseReference(double vx, double vy, double va);
  // Opens a closed door the robot stands in front of (within the door's width, at most 1 m away).
  void sendOpendoorRequest();
  // True while the run goes on: false after Ctrl-C (or SIGTERM) and once the simulator's run has
  // ended (no safety monitor status for more than a second).
  bool ok();
  // "Pico says: ..." in the simulator; the referee records it with the robot's true pose, and
  // "cabinet N" in the text names the cabinet announced.
  void speak(const std::string& text);

 private:
  IO(const IO&) = delete;
  IO& operator=(const IO&) = delete;

  Communication* comm_;
  bool owns_comm_;
};

}  // namespace emc

#endif  // EMC_IO_H_
