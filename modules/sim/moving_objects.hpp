// The scripted parts of the world: actors (the original simulator's moving rectangles), walking
// people and door schedules. Each is advanced by the world in substeps; none allocates then.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "scenario/scenario.hpp"
#include "sim/shapes.hpp"

namespace pp::sim {

// An actor waits at init_pose until the robot centre comes within trigger_radius of it, then moves
// in a straight line to final_pose at `velocity`; with repeat it shuttles back and forth for ever,
// otherwise it stays at final_pose. It keeps init_pose's heading (the original simulator gave its
// objects no angular velocity) and pauses while the robot centre is closer than its half-diagonal
// plus pause_margin (pause_margin < 0: never pauses).
class ActorModel {
 public:
  ActorModel(const scenario::Actor& actor, double pause_margin) noexcept;
  // The substep ending at t_ns, of length dt seconds.
  void step(Vec2 robot_centre, int64_t t_ns, double dt) noexcept;

  Rect rect() const noexcept;
  bool triggered() const noexcept { return triggered_; }
  bool paused() const noexcept { return paused_; }
  bool finished() const noexcept { return finished_; }
  int64_t trigger_time_ns() const noexcept { return trigger_ns_; }
  double travelled() const noexcept { return s_; }  // distance from init_pose along the path

 private:
  scenario::Actor actor_;
  double pause_radius_;
  double path_length_;
  Vec2 dir_;  // unit, init -> final
  double s_ = 0.0;
  int sense_ = 1;  // +1 toward final_pose, -1 back
  bool triggered_ = false, paused_ = false, finished_ = false;
  int64_t trigger_ns_ = -1;
};

// A person stands at waypoints[0] until start_s, then walks the closed polygon of its waypoints
// (last back to first) at `velocity`, for ever. The position is a function of time alone.
class PersonModel {
 public:
  explicit PersonModel(const scenario::Person& person);
  Disc disc_at(int64_t t_ns) const noexcept;

 private:
  scenario::Person person_;
  std::vector<double> cumulative_;  // path length at each waypoint; back() = loop length
};

// A door's state over time: closed_at_start, then each scripted event from its time on.
class DoorSchedule {
 public:
  DoorSchedule() = default;
  explicit DoorSchedule(const std::vector<scenario::DoorEvent>& events_for_this_door);
  bool closed_at(int64_t t_ns) const noexcept;

 private:
  bool closed_at_start_ = false;
  std::vector<std::pair<int64_t, bool>> events_;  // (time, closed), sorted by time
};

// Seconds (scenario) to nanoseconds (simulated clock).
inline int64_t to_ns(double seconds) noexcept {
  return static_cast<int64_t>(seconds * 1e9 + (seconds >= 0 ? 0.5 : -0.5));
}

}  // namespace pp::sim
