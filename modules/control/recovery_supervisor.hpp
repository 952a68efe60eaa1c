// Recovery supervisor: watches progress towards the goal and, when the robot is stuck (no progress
// over a window, the local planner blocked, or commands flipping back and forth), climbs an
// escalation ladder: clear the obstacle layer -> rotate in place (only if the sweep is clear) ->
// back off away from the nearest obstacle (only within the laser's view) -> ask for another route
// -> wait for a person to pass (only if a dynamic object is near) -> report failure. Each level has
// a time budget, the ladder resets only on real progress, and the recovery time per goal is
// bounded, so it cannot loop for long (the original team lost its final run to such a loop). An
// idle guard makes a small safe move whenever the robot has stood still for idle_limit_s (the rule:
// never more than 25 s).
#pragma once

#include <cstdint>

#include "control/clear_motion.hpp"
#include "control/footprint.hpp"
#include "control/local_planner.hpp"
#include "control/twist.hpp"
#include "core/geometry.hpp"

namespace pp::control {

enum class RecoveryLevel : uint8_t { none, clear_obstacles, rotate, back_off, alternative_route, wait_dynamic, failed };
const char* to_string(RecoveryLevel level) noexcept;

struct RecoveryConfig {
  MotionLimits limits;
  Footprint footprint;
  double period_s = 0.05;  // assumed cycle for the first step
  // Stuck detection. Progress: the goal distance (plus 0.2 m per radian of heading error) improves
  // by progress_step, or by a quarter of what is left when that is smaller (final approach).
  double progress_step = 0.10;
  double no_progress_s = 8.0;
  double blocked_s = 3.0;             // the local planner reporting blocked continuously
  double dynamic_patience_s = 5.0;    // added to both while a dynamic object is near (it may move on)
  double dynamic_near = 1.2;          // m, footprint to object edge
  int oscillation_flips = 6;          // command direction reversals ...
  double oscillation_window_s = 6.0;  // ... within this window, without progress
  // Ladder budgets (s).
  double clear_budget_s = 2.0;
  double rotate_budget_s = 7.0;  // about one full turn at rotate_speed
  double back_off_budget_s = 4.0;
  double alternative_budget_s = 15.0;
  double wait_budget_s = 10.0;
  double total_budget_s = 90.0;    // recovery time per goal; then failure is reported
  double rotate_speed = 0.9;       // rad/s
  double back_off_speed = 0.1;     // m/s
  double back_off_distance = 0.2;  // m
  double stop_clearance = 0.06;    // m: recovery motions keep the body this far from every point
  double blind_angle = 1.75;       // rad: directions beyond are not seen by the laser: never backed into
  double block_ahead = 0.6;        // m: block point ahead of the robot when no obstacle is seen
  // Idle guard.
  double idle_limit_s = 20.0;  // < 25 s, so the rule holds with margin
  double nudge_distance = 0.05;
  double nudge_speed = 0.1;
  double still_speed = 0.01;  // below both the robot stands still
  double still_turn = 0.05;
};

struct RecoveryInput {
  double now_s = 0.0;
  Pose2 pose;                    // map frame
  Twist velocity;                // current (the last command sent)
  bool goal_active = true;       // false: no goal; only the idle guard runs
  uint64_t goal_id = 0;          // a new id resets everything (retrying a goal: give it a new id)
  uint32_t path_seq = 0;         // changes with every new path (a longer route is not "no progress")
  LocalOutput local;             // this cycle's local planner output
  const Vec2* points = nullptr;  // obstacles in the robot frame (as LocalInput::points)
  uint32_t point_count = 0;
  bool idle_guard = true;
};

struct RecoveryOutput {
  bool override_command = false;  // send cmd instead of the local planner's
  Twist cmd;
  RecoveryLevel level = RecoveryLevel::none;
  bool clear_obstacles = false;      // this cycle only: clear the costmap's obstacle layer
  bool request_alternative = false;  // this cycle only: close the blocking door / segment and replan
  Vec2 block_point;                  // map frame: where the route is blocked (with request_alternative)
  bool failed = false;               // recovery for this goal is exhausted: the mission decides
  bool nudging = false;              // the idle guard is making its small move
  bool nudge_impossible = false;     // the idle guard found no safe small move
  uint32_t recoveries = 0;           // ladder levels entered for this goal
  double stationary_s = 0.0;
  double recovery_time_s = 0.0;  // spent in the ladder for this goal
};

class RecoverySupervisor {
 public:
  explicit RecoverySupervisor(const RecoveryConfig& config = {});

  void reset(double now_s) noexcept;  // everything, as for a new goal
  RecoveryOutput step(const RecoveryInput& in) noexcept;

  RecoveryLevel level() const noexcept { return level_; }
  const RecoveryConfig& config() const noexcept { return config_; }

 private:
  void enter(RecoveryLevel level, const RecoveryInput& in, RecoveryOutput& out) noexcept;
  void advance_level(const RecoveryInput& in, RecoveryOutput& out) noexcept;
  ClearMotion clear_motion(const RecoveryInput& in) const noexcept;
  bool pick_back_off(const RecoveryInput& in, Vec2& dir) const noexcept;
  bool pick_nudge(const RecoveryInput& in, Twist& motion) const noexcept;
  void note_flip(const Twist& cmd, double now) noexcept;
  int flips_since(double t) const noexcept;

  RecoveryConfig config_;
  bool started_ = false;
  double last_now_ = 0.0;
  uint64_t goal_id_ = 0;
  uint32_t path_seq_ = 0;
  // Progress.
  double best_metric_ = 0.0;
  bool have_metric_ = false;
  double last_progress_ = 0.0;
  double blocked_since_ = -1.0;
  // Ladder.
  RecoveryLevel level_ = RecoveryLevel::none;
  double level_since_ = 0.0;
  double recovery_time_ = 0.0;
  uint32_t recoveries_ = 0;
  double rotate_dir_ = 1.0;
  double rotated_ = 0.0;
  Vec2 back_dir_;
  Pose2 level_start_pose_;
  // Oscillation: times of command reversals (ring).
  static constexpr int kFlipRing = 32;
  double flip_times_[kFlipRing] = {};
  int flip_count_ = 0;
  int last_sign_vx_ = 0;
  int last_sign_w_ = 0;
  // Idle guard.
  double last_move_ = 0.0;
  bool nudging_ = false;
  double nudge_until_ = 0.0;
  Twist nudge_motion_;
};

}  // namespace pp::control
