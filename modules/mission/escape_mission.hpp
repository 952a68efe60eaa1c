// The escape room from the laser alone (no map; robot-frame scan points and odometry only).
// Default strategy "gap": openings in the room wall (gaps) are remembered as candidates (rotating
// in place, bounded, to see them, then moving toward the room's middle and looking again). The robot
// goes to a point in front of the best one, on its centre line, and looks through it: a wall within
// exit_depth behind the entrance is a dead end (an alcove), remembered, and the robot moves on to the
// next candidate; otherwise it drives the corridor on its centre line, bends included, and stops
// once the whole robot is through. It goes round boxes on the way (free_direction.hpp). Alternative "wall-follow": the
// seed's bounded wall follower, which falls back to the gap strategy if it finds no exit in time.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/result.hpp"
#include "mission/clearance_guard.hpp"
#include "mission/corridor_driver.hpp"
#include "mission/event_list.hpp"
#include "mission/free_direction.hpp"
#include "mission/gap_detector.hpp"
#include "mission/opening_memory.hpp"
#include "mission/twist.hpp"
#include "mission/wall_follower.hpp"
#include "msgs/base_command.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/odometry.hpp"
#include "sensing/scan_interpreter.hpp"
#include "sensing/scan_points.hpp"

namespace pp::mission {

enum class EscapeStrategy : uint8_t { gap, wall_follow };

// "gap" or "wall-follow" (also "wall_follow").
Result<EscapeStrategy> parse_escape_strategy(const std::string& name);
const char* to_string(EscapeStrategy s) noexcept;

enum class EscapePhase : uint8_t {
  waiting_for_scan,  // no usable scan yet
  searching,         // turning in place (at most search_angle) looking for the gap
  relocating,        // no gap after a full turn: moving toward the room's middle, then search again
  approaching,       // to the point in front of a candidate, turning to face it; there: look through
  corridor,          // along the corridor's centre line
  wall_follow,       // the alternative strategy is driving
  done,              // through: stopped
};

const char* to_string(EscapePhase p) noexcept;

struct EscapeConfig {
  EscapeStrategy strategy = EscapeStrategy::gap;
  double max_speed = 0.40;                // m/s (robot limit 0.5)
  double max_turn = 1.0;                  // rad/s (robot limit 1.2)
  double search_turn_rate = 0.8;          // rad/s
  double search_angle = 2.0 * kPi + 0.3;  // rad: one full look around, then move
  double search_timeout_s = 15.0;
  double relocate_speed = 0.30;  // m/s
  double relocate_timeout_s = 15.0;
  double approach_speed = 0.35;              // m/s
  double pre_entrance = 0.50;                // m before the entrance line, on the centre line
  double approach_tolerance = 0.08;          // m
  double approach_heading_tolerance = 0.08;  // rad
  double approach_timeout_s = 40.0;
  double idle_limit_s = 10.0;  // no motion this long: small safe move (rule: 25 s)
  OpeningParams openings;      // exit_depth, confirm_detections
  GapParams gap;
  FreeDirectionParams free_direction;
  CorridorParams corridor;
  ClearanceParams clearance;
  WallFollowParams wall_follow;
};

struct EscapeOutput {
  Twist twist;                // robot frame, already limited
  msgs::BaseCommand command;  // the same, as the message for the safety monitor (source mission)
  EventList events;
  MissionStatus status = MissionStatus::running;
};

class EscapeMission {
 public:
  explicit EscapeMission(const EscapeConfig& config = {});

  const EscapeOutput& step(int64_t now_ns, const msgs::LaserScan& scan, const msgs::Odometry& odom) noexcept;
  // The same with the scan already converted (tests, or a node that converts once).
  const EscapeOutput& step(int64_t now_ns, const sensing::ScanPoints& scan, const Pose2& odom) noexcept;

  EscapePhase phase() const noexcept { return phase_; }
  // The openings seen so far (odometry frame) and which were judged dead ends; the one driven to.
  const OpeningMemory& openings() const noexcept { return memory_; }
  int target() const noexcept { return target_; }
  const CorridorDriver& corridor() const noexcept { return driver_; }
  const WallFollower& wall_follower() const noexcept { return wall_follower_; }
  // Largest single rotation of any search turn so far (rad): bounded by search_angle.
  double max_search_rotation() const noexcept { return max_search_rotation_; }
  const EscapeOutput& output() const noexcept { return out_; }

 private:
  void emit(msgs::MissionEventKind kind, const char* fmt, ...) noexcept __attribute__((format(printf, 3, 4)));
  void enter(EscapePhase p) noexcept;
  void observe_gaps(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;
  int deep_target() const noexcept;
  void start_search(const Pose2& odom) noexcept;
  void start_relocate(const Pose2& odom) noexcept;
  void start_approach(int target, const Pose2& odom) noexcept;
  void look_through(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;
  void next_opening(const Pose2& odom) noexcept;
  // Toward robot-frame offset e round what is in the way; *clear: how far the way is clear.
  Twist go_to(const sensing::ScanPoints& scan, Vec2 e, double speed, double* clear = nullptr) noexcept;
  void accumulate(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;
  Twist step_phase(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;
  // One per phase, called by step_phase.
  Twist search(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;
  Twist relocate(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;
  Twist approach(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;
  Twist drive_corridor(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;
  Twist follow_wall(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;
  Twist idle_guard(Twist cmd, const Pose2& odom) noexcept;

  EscapeConfig cfg_;
  GapDetector detector_;
  OpeningMemory memory_;
  FreeDirection free_direction_;
  CorridorDriver driver_;
  WallFollower wall_follower_;
  sensing::ScanInterpreter interpreter_;
  sensing::ScanPoints points_;
  EscapeOutput out_;

  EscapePhase phase_ = EscapePhase::waiting_for_scan;
  double now_ = 0.0;
  int64_t now_ns_ = 0;
  bool started_ = false;
  double start_time_ = 0.0;
  double phase_since_ = 0.0;
  uint64_t event_seq_ = 0;

  int target_ = -1;  // the opening being approached (memory_ index)

  double search_dir_ = 1.0;
  double rotated_ = 0.0;
  double last_theta_ = 0.0;
  double max_search_rotation_ = 0.0;
  int relocations_ = 0;
  Vec2 relocate_target_;
  double heading_offset_ = 0.0;

  // Points seen while turning (odometry frame), for the room-middle estimate.
  std::vector<Vec2> cloud_;
  std::vector<double> scratch_;
  std::size_t cloud_next_ = 0;
  std::size_t cloud_size_ = 0;

  double no_scan_since_ = -1.0;
  double last_no_scan_report_ = 0.0;

  // Idle rule.
  Pose2 still_ref_;
  double still_since_ = 0.0;
  double idle_move_until_ = -1.0;
  Twist last_motion_;
  Twist idle_move_;
};

}  // namespace pp::mission
