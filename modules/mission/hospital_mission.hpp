// The hospital challenge's decision process: localize (never move toward a goal before the pose
// estimate has converged), then visit the cabinets in the given order; at each, stand in the visit
// square facing the cabinet, confirm with the laser, and announce "I arrived at cabinet N".
// Every change of the decision state is a readable MissionEvent (the seed's signalling function).
// Plain state machine: one step per call (10-20 Hz), no allocation after create().
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/result.hpp"
#include "map/map.hpp"
#include "mission/event_list.hpp"
#include "msgs/base_command.hpp"
#include "msgs/nav_goal.hpp"
#include "msgs/nav_status.hpp"
#include "msgs/pose_estimate.hpp"
#include "msgs/safety_status.hpp"

namespace pp::mission {

enum class HospitalState : uint8_t {
  localizing,         // waiting for the pose estimate to converge, rotating slowly in place
  navigating,         // NavGoal = the current cabinet's target pose
  waiting_for_route,  // the planner found no route: hold, then ask again (never give up)
  aligning,           // arrived: confirming in-square, facing, and the laser front check
  nudging,            // front check failed: small rotations in place, bounded
  announcing,         // "I arrived at cabinet N" was said; holding still briefly
  relocalizing,       // localization lost mid-run: stopped, rotating until converged again
  done,               // every cabinet visited
};

const char* to_string(HospitalState s) noexcept;

struct HospitalConfig {
  double converge_hold_s = 1.0;        // converged continuously this long before the first goal
  double localize_turn_rate = 0.4;     // rad/s while not converged
  double localize_sweep_s = 15.0;      // reverse the turn direction after this long
  double localize_report_s = 30.0;     // "still localizing" event period
  double lost_debounce_s = 0.5;        // not converged this long mid-run = lost
  double goal_tolerance_xy = 0.08;     // m (at most a quarter of the cabinet's front length)
  double goal_tolerance_theta = 0.05;  // rad
  double facing_tolerance = 0.12;      // rad: "facing" by the pose estimate (rule: 10 deg)
  double settle_s = 2.0;               // after arrived: time to be in the square and facing
  int turn_after_repositions = 2;      // in the square but off the heading after this many: turn
  double turn_gain = 1.0;              // 1/s on the heading error while turning to face
  double turn_rate = 0.3;              // rad/s at most
  double turn_timeout_s = 6.0;         // then reposition again
  int front_confirm_steps = 3;         // consecutive front checks needed
  double front_window_s = 1.5;         // time for the front check before a nudge
  int max_nudges = 3;                  // nudge pattern +a, -2a, +a (ends where it began)
  double nudge_turn_rate = 0.15;       // rad/s
  double nudge_s = 0.4;                // one unit of nudge rotation (a = rate * nudge_s)
  double nudge_pause_s = 0.6;          // still time after each nudge to look again
  double announce_hold_s = 1.0;
  double route_retry_s = 3.0;      // wait after no_route before asking again
  double blocked_replan_s = 10.0;  // blocked this long: re-issue the goal (replan)
  double nav_timeout_s = 180.0;    // no arrival this long: re-issue the goal
  double idle_limit_s = 20.0;      // standing still this long: small safe move (rule: 25 s)
  double idle_move_s = 1.5;
  double idle_turn_rate = 0.3;   // rad/s
  double still_distance = 0.05;  // m: moving less than this ...
  double still_angle = 0.10;     // rad: ... and turning less than this counts as still
};

struct HospitalInput {
  int64_t now_ns = 0;
  bool pose_valid = false;   // a PoseEstimate has been received
  msgs::PoseEstimate pose;   // map frame, with its converged flag
  msgs::NavStatus nav;       // only heeded when nav.goal_id is the current goal's id
  bool front_check = false;  // sensing: a straight line ahead, perpendicular to x
  msgs::SafetyState safety = msgs::SafetyState::ok;
};

struct HospitalOutput {
  // What navigation should pursue; always valid. active == false: stop and hold. Every new
  // goal (including a new hold) has a new id.
  msgs::NavGoal goal;
  // When true this step, `command` (robot frame, source mission) replaces the controller's output
  // (localization rotation, turning to face a cabinet, nudges, idle moves). The goal is still
  // published (a hold while the mission turns the robot itself).
  bool has_command = false;
  msgs::BaseCommand command;
  EventList events;  // this step's events
  MissionStatus status = MissionStatus::running;
};

class HospitalMission {
 public:
  // Checks the order against the map (each cabinet must exist; its target must lie in its visit
  // square and face it) and copies what it needs. Errors name the order index and cabinet.
  static Result<HospitalMission> create(const map::Map& map, const std::vector<int>& order,
                                        const HospitalConfig& config = {});

  const HospitalOutput& step(const HospitalInput& in) noexcept;

  HospitalState state() const noexcept { return state_; }
  // Position in the order (0-based) being worked on; == order size when done.
  int order_index() const noexcept { return index_; }
  int visited() const noexcept { return visited_; }
  // The target pose used for the i-th cabinet of the order.
  const Pose2& target(int order_index) const noexcept { return cabinets_[order_index].target; }
  const HospitalOutput& output() const noexcept { return out_; }
  uint64_t goal_id() const noexcept { return goal_.id; }

 private:
  HospitalMission(std::vector<map::Cabinet> cabinets, std::vector<int> order, const HospitalConfig& config);

  void enter(HospitalState s) noexcept;
  void emit(msgs::MissionEventKind kind, int cabinet, const char* fmt, ...) noexcept
      __attribute__((format(printf, 4, 5)));
  void emit_state(const char* fmt, ...) noexcept __attribute__((format(printf, 2, 3)));
  void new_target_goal() noexcept;
  void new_hold_goal() noexcept;
  void start_cabinet(const char* why) noexcept;
  void command(double w) noexcept;
  bool in_square_and_facing(const msgs::PoseEstimate& pose, double* heading_error) const noexcept;
  bool check_lost() noexcept;
  void track_idle(const HospitalInput& in) noexcept;

  void step_localizing(const HospitalInput& in) noexcept;
  void step_navigating(const HospitalInput& in) noexcept;
  void step_waiting_for_route(const HospitalInput& in) noexcept;
  void step_aligning(const HospitalInput& in) noexcept;
  void step_nudging(const HospitalInput& in) noexcept;
  void step_announcing(const HospitalInput& in) noexcept;
  void step_relocalizing(const HospitalInput& in) noexcept;
  void announce() noexcept;

  std::vector<map::Cabinet> cabinets_;  // in visit order
  std::vector<int> order_;
  HospitalConfig cfg_;

  HospitalOutput out_;
  HospitalState state_ = HospitalState::localizing;
  double now_ = 0.0;
  int64_t now_ns_ = 0;
  bool started_ = false;
  double start_time_ = 0.0;
  double state_since_ = 0.0;
  uint64_t event_seq_ = 0;
  uint64_t next_goal_id_ = 1;
  msgs::NavGoal goal_;
  int index_ = 0;
  int visited_ = 0;

  // Localization.
  double converged_since_ = -1.0;
  double unconverged_since_ = -1.0;
  double last_localize_report_ = 0.0;

  // Navigation of the current goal.
  msgs::NavState nav_state_ = msgs::NavState::idle;
  bool nav_seen_ = false;
  double goal_since_ = 0.0;
  double blocked_since_ = -1.0;
  int route_attempts_ = 0;
  int repositions_ = 0;
  bool turning_ = false;
  double turn_since_ = 0.0;

  // Alignment.
  int front_ok_steps_ = 0;
  double window_start_ = 0.0;
  int nudges_done_ = 0;
  bool nudges_exhausted_ = false;
  double nudge_start_ = 0.0;

  // Idle rule.
  bool idle_ref_valid_ = false;
  Pose2 idle_ref_;
  double still_since_ = 0.0;
  double idle_move_until_ = -1.0;
  double idle_dir_ = 1.0;

  msgs::SafetyState safety_ = msgs::SafetyState::ok;
};

}  // namespace pp::mission
