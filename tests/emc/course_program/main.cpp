// A small course-style emc program, written only against the course framework's API: drive
// forward until the laser sees a wall (or a closed door) 0.5 m ahead, ring the door bell, wait,
// turn a quarter turn left, print odometry on the way, announce a cabinet, and end.
#include <emc/io.h>
#include <emc/rate.h>

#include <cmath>
#include <iostream>

namespace {

const double kPi = 3.14159265358979323846;

// Nearest real return within +-0.15 rad of straight ahead; "no return" beams (outside
// [range_min, range_max]) are skipped. A large number when nothing is ahead.
double front_distance(const emc::LaserData& scan) {
  double nearest = 1e9;
  for (unsigned i = 0; i < scan.ranges.size(); ++i) {
    const double angle = scan.angle_min + i * scan.angle_increment;
    const double r = scan.ranges[i];
    if (std::fabs(angle) <= 0.15 && r >= scan.range_min && r <= scan.range_max && r < nearest) nearest = r;
  }
  return nearest;
}

double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

}  // namespace

int main() {
  emc::IO io;
  emc::Rate rate(20);
  emc::LaserData scan;
  emc::OdometryData odom;
  emc::ControlEffort effort;
  bool have_scan = false, have_odom = false;
  enum State { forward, at_wall, turning, done } state = forward;
  int cycles_in_state = 0;
  double turn_start = 0.0;

  while (io.ok()) {
    if (io.readLaserData(scan)) have_scan = true;
    if (io.readOdometryData(odom)) {
      if (!have_odom || cycles_in_state % 10 == 0)
        std::cout << "odometry: x " << odom.x << " y " << odom.y << " a " << odom.a << std::endl;
      have_odom = true;
    }
    io.readControlEffort(effort);
    ++cycles_in_state;

    if (state == forward) {
      if (have_scan && front_distance(scan) < 0.5) {
        io.sendBaseReference(0, 0, 0);
        std::cout << "wall ahead at " << front_distance(scan) << " m: ringing the door bell" << std::endl;
        io.sendOpendoorRequest();
        state = at_wall;
        cycles_in_state = 0;
      } else if (have_scan) {
        io.sendBaseReference(0.3, 0, 0);
      }
    } else if (state == at_wall) {
      io.sendBaseReference(0, 0, 0);
      if (cycles_in_state >= 20 && have_odom) {  // a second for the door
        std::cout << "ahead after the door bell: " << front_distance(scan) << " m" << std::endl;
        turn_start = odom.a;
        state = turning;
        cycles_in_state = 0;
      }
    } else if (state == turning) {
      if (std::fabs(wrap(odom.a - turn_start)) >= kPi / 2) {
        io.sendBaseReference(0, 0, 0);
        std::cout << "turned: x " << odom.x << " y " << odom.y << " a " << odom.a << std::endl;
        io.speak("I arrived at cabinet 0");
        state = done;
        cycles_in_state = 0;
      } else {
        io.sendBaseReference(0, 0, 0.6);
      }
    } else {
      io.sendBaseReference(0, 0, 0);
      if (cycles_in_state >= 10) break;
    }
    rate.sleep();
  }
  std::cout << "control effort: " << effort.x << " " << effort.y << " " << effort.th << std::endl;
  if (state != done) {
    std::cout << "stopped before the end (Ctrl-C or the run ended)" << std::endl;
    return 1;
  }
  return 0;
}
