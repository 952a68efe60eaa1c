// The simulated PICO world: ground truth of the robot and of everything around it, stepped by
// simulated time in nanoseconds. The world's clock starts at 0; scenario times are seconds from 0.
// Plain C++, no threads, no bus: a bus node drives it (advance_to / command / scan / odometry) and
// feeds the referee from the truth accessors. After create(), no call allocates or throws.
//
// Call order does not change the physics: scan() and odometry() first advance the world to their
// time. Asking for a time earlier than now() samples the present instead (the clock never runs
// backwards). All randomness comes from one std::mt19937_64 seeded by scenario.seed, split at
// construction into independent streams (start pose, laser noise, wheel factors, odometry noise,
// faults), so for example calling scan() more often does not change the wheel factors.
//
// Scenario faults the world injects, active for t in [from_s, to_s] (both inclusive), and what
// their magnitude means:
//   laser_dropout    scan() returns false: no new scan.
//   frozen_scan      scan() repeats the last delivered ranges (bit for bit) with a new stamp and seq.
//   bad_ranges       round(magnitude * beams) distinct beams (all when magnitude <= 0 or >= 1),
//                    drawn from the seed, become NaN, +inf, 0, NaN, ... in turn.
//   odom_jump        at from_s the odometry pose jumps `magnitude` m along its own heading, once,
//                    and stays offset.
//   wheel_slip       the true motion is scaled by (1 - magnitude); odometry reports the command.
//   person_in_front  at from_s a standing person (radius person_in_front_radius_m) appears with a
//                    gap of 0.3 m (magnitude if > 0) between it and the footprint, along the
//                    direction of travel (the heading when slower than 0.05 m/s); gone after to_s,
//                    or never gone when to_s <= from_s.
//   box_in_path      the same with a 0.4 x 0.4 m box (box_in_path_size_m), gap 0.6 m (magnitude if
//                    > 0), aligned with the direction of travel.
//   kidnap           at from_s the robot is carried `magnitude` m (2 m when <= 0) to a free pose
//                    with the same heading, once; odometry does not notice (a kidnapping).
// controller_stall, controller_kill, absurd_command and clock_jump belong to other layers and are
// ignored here (a non-finite command is still treated as a stop and counted).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/result.hpp"
#include "map/map.hpp"
#include "msgs/ground_truth.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/odometry.hpp"
#include "scenario/scenario.hpp"
#include "sim/base_model.hpp"
#include "sim/moving_objects.hpp"
#include "sim/params.hpp"
#include "sim/rng.hpp"
#include "sim/segment_grid.hpp"
#include "sim/shapes.hpp"

namespace pp::sim {

enum class ObstacleKind { none, wall, door, box, actor, person };

// The nearest obstacle to the footprint: the kind and its index (wall: static segment index,
// door: map door index, box/actor/person: index in boxes()/actors()/people()).
struct Nearest {
  double distance = INFINITY;  // exact footprint-to-obstacle distance, 0 when touching
  ObstacleKind kind = ObstacleKind::none;
  int index = -1;
};

struct BoxState {
  Rect rect;
  bool present = true;    // injected boxes are absent outside their fault window
  bool injected = false;  // from a box_in_path fault
};

struct PersonState {
  Disc disc;
  bool present = true;
  bool injected = false;  // from a person_in_front fault (standing still)
};

struct ActorState {
  Rect rect;
  bool triggered = false;
  bool paused = false;
  bool finished = false;
  int64_t triggered_at_ns = -1;
};

class World {
 public:
  // Fails (naming the scenario key) on a door index outside the map, a person without waypoints,
  // a non-positive size, `start: random` without a start_area or with no free pose in it, or
  // parameters out of range.
  static Result<World> create(const map::Map& map, const scenario::Scenario& scenario, const SimParams& params = {});

  // Integrates everything up to t_ns in substeps of params.substep_ns (the last one may be shorter).
  void advance_to(int64_t t_ns) noexcept;

  // A velocity request (robot frame) that takes effect at max(t_ns, now()); the world is advanced
  // to t_ns first. It is clipped to the limits; a non-finite component means stop.
  void command(double vx, double vy, double w, int64_t t_ns) noexcept;

  // One laser sweep from the true pose at t_ns. Returns false (and leaves `out` untouched) when
  // no new scan arrives (laser_dropout): the caller must not publish then, as the original
  // emc::IO readLaserData returned false. The caller decides the rate (PICO: 30 Hz).
  bool scan(int64_t t_ns, msgs::LaserScan& out) noexcept;

  // Wheel odometry at t_ns in its own frame (starts at 0,0,0), theta in (-pi, pi]; the twist is
  // the ideal (commanded, limited) one. Always produces a sample.
  void odometry(int64_t t_ns, msgs::Odometry& out) noexcept;

  // --- ground truth, for the referee and the pictures only ---
  void ground_truth(msgs::GroundTruth& out) noexcept;  // stamp = now(), own seq
  int64_t now() const noexcept { return now_ns_; }
  Pose2 pose() const noexcept { return pose_; }                      // map frame
  Twist twist() const noexcept { return true_twist_; }               // true, robot frame
  Twist base_twist() const noexcept { return base_.ideal(); }        // ideal (what odometry integrates)
  Twist commanded() const noexcept { return base_.last_command(); }  // the base's last command, clipped
  Pose2 start_pose() const noexcept { return start_; }
  const std::array<double, 3>& wheel_factors() const noexcept { return base_.wheel_factors(); }
  const SimParams& params() const noexcept { return params_; }

  const std::vector<Segment>& static_segments() const noexcept { return grid_.segments(); }
  int door_count() const noexcept { return static_cast<int>(doors_.size()); }
  bool door_closed(int door) const noexcept;
  const std::vector<Segment>& door_sides(int door) const noexcept;

  // The course simulator's door bell (emc::IO::sendOpendoorRequest): opens every closed door the
  // robot centre `robot` stands in front of, i.e. within the door's width along the doorway and at
  // most kDoorRequestReach from the door's centre line across it (either side). A door opened
  // this way stays open for the rest of the run, whatever its schedule says. Returns whether a
  // door opened. No allocation.
  static constexpr double kDoorRequestReach = 1.0;  // m, as the course simulator
  bool request_open_door(const Pose2& robot) noexcept;
  const std::vector<BoxState>& boxes() const noexcept { return boxes_; }
  const std::vector<ActorState>& actors() const noexcept { return actor_states_; }
  const std::vector<PersonState>& people() const noexcept { return people_states_; }

  // Minimum exact distance from the robot's footprint (at the true pose, or at `pose`) to every
  // obstacle present now: walls, cabinets, closed doors, boxes, actors, people. 0 when touching.
  double clearance() const noexcept { return nearest().distance; }
  Nearest nearest() const noexcept { return nearest_at(pose_); }
  double clearance_at(const Pose2& pose) const noexcept { return nearest_at(pose).distance; }
  Nearest nearest_at(const Pose2& pose) const noexcept;

  // Contact: the footprint touches an obstacle (a motion into it was stopped at contact, or
  // something moved into the robot). The base never drives through anything.
  bool in_contact() const noexcept { return in_contact_; }
  uint64_t contact_events() const noexcept { return contact_events_; }  // onsets since start
  // True when the robot was in contact at any substep since the previous call; resets the latch.
  bool consume_contact() noexcept;

  uint64_t non_finite_commands() const noexcept { return non_finite_commands_; }

 private:
  struct Door {
    std::vector<Segment> sides;
    Vec2 centre;
    double radius = 0.0;
    DoorSchedule schedule;
    bool closed = false;
    bool opened_on_request = false;  // request_open_door: open for good
    double close_within_m = -1.0;    // > 0: closes for good once the robot comes this close
    bool shut_by_approach = false;
  };
  struct FaultWindow {
    scenario::FaultKind kind;
    int64_t from_ns = 0, to_ns = 0;
    double magnitude = 0.0;
    bool fired = false;
    int object = -1;  // injected box / person index
  };

  World(const map::Map& map, const scenario::Scenario& scenario, const SimParams& params);
  Result<bool> init(const map::Map& map, const scenario::Scenario& scenario);
  void step(int64_t dt_ns) noexcept;
  void update_objects(int64_t t_ns, double dt) noexcept;
  void fire_faults(int64_t t_ns) noexcept;
  void kidnap(double distance) noexcept;
  bool fault_active(scenario::FaultKind kind, int64_t t_ns, double* magnitude = nullptr) const noexcept;
  bool blocked(const Pose2& from, const Pose2& to) const noexcept;
  bool overlaps_anything(const Pose2& pose) const noexcept;
  void cast_scan(float* ranges) noexcept;
  void redraw_wheel_factors() noexcept;

  SimParams params_;
  SegmentGrid grid_;
  std::vector<Door> doors_;
  std::vector<BoxState> boxes_;
  std::vector<ActorModel> actors_;
  std::vector<ActorState> actor_states_;
  std::vector<PersonModel> people_;  // scripted people; injected ones follow in people_states_
  std::vector<PersonState> people_states_;
  std::vector<FaultWindow> faults_;

  Rng rng_start_, rng_laser_, rng_wheels_, rng_odom_, rng_faults_;
  BaseModel base_;
  int64_t now_ns_ = 0;
  int64_t substep_ns_ = 1'000'000;
  int64_t wheel_period_ns_ = 0;
  int64_t next_wheel_draw_ns_ = 0;
  Pose2 start_;
  Pose2 pose_;
  Twist true_twist_;

  Pose2 odom_;              // odometry frame pose
  double odom_dist_ = 0.0;  // travelled since the last odometry sample (for the noise)
  double odom_turn_ = 0.0;
  uint64_t odom_seq_ = 0;

  std::vector<Vec2> beam_dirs_;  // robot frame
  std::vector<float> last_ranges_;
  bool has_last_scan_ = false;
  uint64_t scan_seq_ = 0;
  std::vector<int> shuffle_;  // bad_ranges beam selection
  uint64_t truth_seq_ = 0;
  std::vector<Segment> dyn_segments_;  // scratch for scan(): sides of closed doors, boxes, actors
  struct DynObject {
    Vec2 centre;
    double radius;
    uint32_t first, count;
  };
  std::vector<DynObject> dyn_objects_;
  std::vector<Disc> dyn_discs_;

  bool in_contact_ = false;
  bool contact_latch_ = false;
  uint64_t contact_events_ = 0;
  uint64_t non_finite_commands_ = 0;
};

}  // namespace pp::sim
