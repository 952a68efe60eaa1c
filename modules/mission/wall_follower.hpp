// The seed's six-phase escape wall follower (--strategy wall-follow), fixed so it cannot spin
// forever: every rotation is bounded in angle and time with a fallback, the exit-alignment cone is
// narrow (36 beams, the seed's own fix of 160), and the corridor is driven on its centre line.
// Phases: 1 find a wall, 2 align parallel (wall on the right), 3 follow it looking for a free cone
// on the right, 4 line up with the exit (centre it, then turn into it), 5 drive the corridor, 6 stop.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "mission/corridor_driver.hpp"
#include "mission/event_list.hpp"
#include "mission/twist.hpp"
#include "sensing/line_extractor.hpp"
#include "sensing/lines.hpp"
#include "sensing/scan_points.hpp"

namespace pp::mission {

enum class WallFollowPhase : uint8_t {
  find_wall,    // 1: straight ahead until a wall is in the forward cone
  align_wall,   // 2: turn until the nearest wall is on the right (bounded)
  follow_wall,  // 3: along the wall; a free cone on the right = the exit
  turn_corner,  // 3': wall ahead: turn left a quarter (bounded), then follow the new wall
  pass_exit,    // 4a: drive past the opening to measure its width
  centre_exit,  // 4b: back up to the opening's middle
  align_exit,   // 4c: turn right through the narrow-cone-free interval, face its middle (bounded)
  corridor,     // 5: drive the corridor's centre line
  done,         // 6: stopped past the corridor
  gave_up,      // no exit found in follow_timeout_s: the caller falls back to the gap strategy
};

const char* to_string(WallFollowPhase p) noexcept;

// True when no beam within a cone of `beams` beams (of `increment` rad) around straight ahead
// returns closer than free_range; beams without a return are free. The seed's phase 4 used 160
// beams (+-0.32 rad), which a corridor seen from its entrance never clears: it turned forever.
bool narrow_cone_free(const sensing::ScanPoints& scan, int beams, double increment, double free_range) noexcept;

struct WallFollowParams {
  double speed = 0.35;                  // m/s
  double wall_distance = 0.45;          // m kept to the wall on the right
  double detect_distance = 0.60;        // m: a wall this close in the forward cone
  double front_half_cone = 0.35;        // rad
  double side_half_cone = 0.15;         // rad around -pi/2: the exit look
  double exit_free_extra = 0.80;        // m beyond the wall distance: "no wall on the right"
  int exit_cone_beams = 36;             // the narrow forward cone of phase 4 (the seed's fix)
  double beam_increment = 4.0 / 999.0;  // rad per beam (PICO)
  double exit_free_range = 1.5;         // m the narrow cone must see past
  double corridor_max_width = 1.7;      // m: a wall this close on the left too means "in the corridor"
  double turn_rate = 0.6;               // rad/s
  double max_turn_s = 8.0;              // bound on every rotate phase
  double find_wall_timeout_s = 30.0;
  double max_pass_distance = 2.0;   // m: an opening wider than this is not the exit
  double follow_timeout_s = 150.0;  // then give up (caller falls back)
};

class WallFollower {
 public:
  explicit WallFollower(const WallFollowParams& params = {}, const CorridorParams& corridor = {})
      : p_(params), driver_(corridor) {}

  void start(const Pose2& odom, double now_s) noexcept;
  // One step: a robot-frame request; phase changes are appended to `events` (prefix "[escape]").
  Twist step(const sensing::ScanPoints& scan, const Pose2& odom, double now_s, int64_t now_ns, uint64_t& seq,
             EventList& events) noexcept;

  WallFollowPhase phase() const noexcept { return phase_; }
  const CorridorDriver& driver() const noexcept { return driver_; }
  // Largest single rotation of any rotate phase so far (rad): bounded by construction.
  double max_rotation() const noexcept { return max_rotation_; }

 private:
  // One step's inputs, handed to the phase that runs it.
  struct Step {
    const sensing::ScanPoints& scan;
    const Pose2& odom;
    double now_s;
    int64_t now_ns;
    uint64_t& seq;
    EventList& events;
    double in_phase;  // s since the phase began
  };
  Twist find_wall(Step& c) noexcept;
  Twist align_wall(Step& c) noexcept;
  Twist follow_wall(Step& c) noexcept;
  Twist turn_corner(Step& c) noexcept;
  Twist pass_exit(Step& c) noexcept;
  Twist centre_exit(Step& c) noexcept;
  Twist align_exit(Step& c) noexcept;
  Twist corridor(Step& c) noexcept;
  // Enters `next` and tells why.
  void say(Step& c, WallFollowPhase next, const char* why) noexcept;
  void enter(WallFollowPhase p, const Pose2& odom, double now_s) noexcept;
  // right: the right wall's distance when known (< 0: measure it); angle: its direction.
  bool enter_corridor_if_in_one(const sensing::ScanPoints& scan, const Pose2& odom, double right, double angle,
                                double now_s, int64_t now_ns, uint64_t& seq, EventList& events) noexcept;

  WallFollowParams p_;
  CorridorDriver driver_;
  sensing::LineExtractor extractor_;
  sensing::Lines lines_;
  WallFollowPhase phase_ = WallFollowPhase::find_wall;
  double phase_since_ = 0.0;
  double follow_since_ = 0.0;
  Pose2 phase_pose_;
  double rotated_ = 0.0;
  double last_theta_ = 0.0;
  double max_rotation_ = 0.0;
  double hold_heading_ = 0.0;
  double pass_travel_ = 0.0;
  double exit_width_ = 1.0;
  double free_from_ = 0.0;  // rotation (rad) where the narrow cone first saw free
  bool free_seen_ = false;
  bool blocked_seen_ = false;
  double last_wall_distance_ = 0.45;
  double free_to_ = 0.0;
  bool facing_middle_ = false;
  double middle_heading_ = 0.0;
};

}  // namespace pp::mission
