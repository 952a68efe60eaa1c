// Local planner for the holonomic base: each cycle, velocities (vx, vy, w) reachable within the
// acceleration limits are sampled, each held constant along an exact arc and swept against the laser
// points with the rectangular footprint, and the admissible ones (able to stop before coming within
// stop_clearance) are scored on progress along the path, distance to it, heading alignment,
// clearance, the predicted distance to moving objects (people do not avoid the robot: standing in
// their way scores as badly as driving into them, so it steps aside) and speed. Near the goal a
// holonomic pose controller takes over and drives to the exact (x, y, theta). Limits: |(vx, vy)| <= 0.5, |w| <= 1.2,
// acceleration, and at most 0.3 m/s while a dynamic object is near. Call reset() for a new goal, set_path() for every
// new plan. No allocation after construction.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "control/footprint.hpp"
#include "control/path_tracker.hpp"
#include "control/twist.hpp"
#include "core/geometry.hpp"
#include "core/robot.hpp"
#include "msgs/obstacles.hpp"
#include "msgs/path.hpp"

namespace pp::control {

struct LocalPlannerConfig {
  MotionLimits limits;
  Footprint footprint;
  double period_s = 0.05;        // used when LocalInput::dt is not positive
  double horizon_s = 1.2;        // constant-velocity sweep checked for collision
  double score_horizon_s = 1.0;  // where a trajectory's end pose is scored
  // The body is never planned closer than this to a laser point: the 5 cm rule plus 1 cm of laser
  // noise. The sweep is conservative by up to check_resolution more.
  double stop_clearance = 0.06;
  double check_resolution = 0.01;  // m: sweep step beyond what admissibility needs
  double preferred_clearance = 0.20;
  // Speed is capped to dynamic_speed_cap while a dynamic object's edge is within this distance of the
  // footprint (0.8 m rule + margin for reaction).
  double dynamic_slow_radius = 0.95;
  double dynamic_speed_cap = robot::kMaxSpeedNearDynamic;
  double dynamic_keep = 0.25;  // m: preferred footprint-to-box distance, predicted (the track's box itself)
  // Moving objects are predicted at their tracked velocity this far ahead. People do not avoid the
  // robot, so standing still in their way is a collision too: each sample is judged by where it
  // leads, its change of velocity carried on for dynamic_react_s (within the limits) and held
  // until the sweep's horizon or its first static contact, then standing there.
  double dynamic_horizon_s = 4.0;
  double dynamic_react_s = 0.5;
  double lookahead = 0.6;      // m along the path for the pursuit sample and heading
  double path_width = 0.3;     // normalises the distance-to-path cost
  double heading_blend = 1.0;  // m before the goal: the wanted heading becomes the goal's
  // The laser sees +-2 rad; behind the robot is blind (an unseen box there was hit in testing).
  // Translating in a direction beyond blind_angle is only allowed back along the robot's own trail
  // (where its body just was) and at most at blind_speed; otherwise the robot turns first. Points
  // from the costmap behind the robot (walls, remembered obstacles) make such moves safer still.
  double blind_angle = 1.75;    // rad
  double blind_speed = 0.1;     // m/s
  double trail_spacing = 0.05;  // m between remembered trail points
  double trail_lookback = 0.2;  // m: backing must head towards where the robot was this far back
  double trail_cone = 0.8;      // rad: ... within this angle
  // Final approach: when the goal is this close and the path nearly done, or the path done and the
  // goal within final_approach_max (an approach point), the pose controller drives.
  double final_approach_radius = 0.45;
  double final_approach_max = 1.0;
  double final_speed = 0.25;
  double final_gain = 1.2;         // 1/s
  double final_turn = 0.8;         // rad/s
  double final_turn_gain = 1.5;    // 1/s
  double tolerance_xy = 0.03;      // arrived: defaults when LocalInput gives none
  double tolerance_theta = 0.035;  // 2 degrees
  double arrive_speed = 0.02;      // ... and nearly stopped
  double arrive_turn = 0.05;
  // Cost weights.
  double w_progress = 1.0;
  double w_path = 0.5;
  double w_heading = 0.3;
  double w_clearance = 0.3;
  double w_dynamic = 4.0;
  double w_speed = 0.1;
  double w_collision = 2.0;
};

struct LocalInput {
  Pose2 pose;                 // map frame
  Twist velocity;             // robot frame: the base's current velocity (the last command)
  Pose2 goal;                 // map frame, exact final pose
  double tolerance_xy = 0.0;  // <= 0: the configuration's
  double tolerance_theta = 0.0;
  // Obstacles in the robot frame: the laser returns (scan_to_points) plus stand-ins for the blind
  // sector behind (append_blind_points with the map's segments, ScanMemory::append_blind).
  const Vec2* points = nullptr;
  uint32_t point_count = 0;
  const msgs::Obstacles* obstacles = nullptr;  // map frame; only dynamic ones are used
  double dt = 0.0;                             // s since the last cycle; <= 0: the configured period
};

enum class LocalStatus : uint8_t { idle, following, final_approach, arrived, blocked };
const char* to_string(LocalStatus status) noexcept;

struct LocalOutput {
  Twist cmd;
  LocalStatus status = LocalStatus::idle;
  double distance_to_goal = 0.0;  // m: rest of the path, then straight to the goal
  double heading_error = 0.0;     // rad: goal heading minus current heading
  double clearance = 0.0;         // m: footprint to the nearest point now (at most 1 m)
  double nearest_dynamic = std::numeric_limits<double>::infinity();  // footprint to a dynamic object's edge
  double speed_cap = 0.0;                                            // the cap applied this cycle (m/s)
  double progress = 0.0;                                             // m along the path
  uint32_t samples = 0;                                              // trajectories evaluated
  uint32_t admissible = 0;                                           // of which admissible
};

class LocalPlanner {
 public:
  static constexpr uint32_t kMaxPoints = 2048;
  static constexpr uint32_t kMaxSamples = 64;

  explicit LocalPlanner(const LocalPlannerConfig& config = {});

  // A new global path (map frame). Progress is re-found by projection on the next step.
  void set_path(const msgs::Path& path) noexcept;
  void clear_path() noexcept;
  // Forget progress, final-approach and arrival latches (a new goal).
  void reset() noexcept;

  LocalOutput step(const LocalInput& in) noexcept;

  const LocalPlannerConfig& config() const noexcept { return config_; }
  const PathTracker& path() const noexcept { return tracker_; }

 private:
  struct Sweep {
    double t_collide;  // first time the body is within the threshold (infinity: never in the horizon)
    double c_min;      // smallest clearance before that
  };
  struct Dynamic {
    Vec2 p;  // robot frame
    Vec2 v;
    double r;       // half-diagonal of the track's box: the bound for the speed cap
    double hx, hy;  // half the box's sides along the map's x and y (tracks are map-aligned boxes)
  };
  Sweep sweep(const Twist& v, double horizon, double need, double dt) const noexcept;
  double need_time(const Twist& v, double dt) const noexcept;
  double clearance_at(const Pose2& pose, double cap) const noexcept;
  bool admissible(const Twist& v, const Sweep& s, double dt) const noexcept;
  // True when v translates into the blind sector in a way the trail does not vouch for.
  bool blind(const Twist& v, const Pose2& pose) const noexcept;
  void remember(Vec2 position) noexcept;
  // How close the motion `u` (held for at most `t_move`, then standing) brings the body to the
  // predicted dynamic objects over dynamic_horizon_s: 0 when they stay dynamic_keep away, growing
  // without bound with the predicted overlap, sooner counting more.
  double dynamic_cost(const Twist& u, double t_move) const noexcept;
  // dynamic_cost of the sample v from the current velocity vel, its change of velocity carried on
  // for dynamic_react_s (within the limits and cap), held until the sweep's first static contact.
  double intent_dynamic_cost(const Twist& v, const Twist& vel, double dt, double cap) const noexcept;
  double wanted_heading(double s, double goal_theta, double goal_gap) const noexcept;
  double wrapped_pursuit_heading(double goal_theta, double goal_gap) const noexcept;
  void final_step(const LocalInput& in, double dt, LocalOutput& out) noexcept;
  void follow_step(const LocalInput& in, double dt, LocalOutput& out) noexcept;

  LocalPlannerConfig config_;
  PathTracker tracker_;
  double s_ = 0.0;
  bool have_progress_ = false;
  bool final_ = false;
  bool arrived_ = false;
  double clear_now_ = 0.0;
  double threshold_ = 0.0;  // the sweep's threshold: stop_clearance
  double clear_eff_ = 0.0;  // clearance now with the per-point offsets
  bool have_offsets_ = false;
  uint32_t n_points_ = 0;
  // Points within reach_ of the robot, ordered by bucket of a kBucket grid over [-reach_, reach_]^2.
  static constexpr double kBucket = 0.2;
  double reach_ = 0.0;
  int buckets_per_side_ = 1;
  std::vector<uint32_t> bucket_start_;  // buckets^2 + 1 prefix sums into points_
  std::vector<uint32_t> bucket_fill_;
  Vec2 points_[kMaxPoints];
  double offsets_[kMaxPoints];  // added to each point's distance: max(0, stop - distance now)
  Vec2 scratch_[kMaxPoints];
  uint32_t scratch_bucket_[kMaxPoints];
  static constexpr uint32_t kTrail = 64;
  Vec2 trail_[kTrail];  // map frame, newest at trail_head_ - 1
  uint32_t trail_count_ = 0;
  uint32_t trail_head_ = 0;
  uint32_t n_dynamic_ = 0;
  double dynamic_theta_ = 0.0;  // the robot's heading (map frame) when dynamic_ was filled
  Dynamic dynamic_[msgs::Obstacles::kMaxObstacles];
};

}  // namespace pp::control
