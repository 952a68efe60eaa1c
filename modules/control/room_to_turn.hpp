// Room to turn: a turn in place asked for beside a wall or a person (the mission turning the robot to
// localize again, or its small move after standing still) sweeps the body's corners into it. The
// safety monitor refuses that, and the robot stands still, in a hallway in people's way:
// hospital_crowd seed 6 stood so for 117 s, lost, facing the hallway's wall; seeds 10, 12 and 20
// stood 40 s, their first small move refused for what the monitor remembered behind them. A turn
// that is not clear either way becomes a slow step away from the nearest point (along the body's
// normal there), within the laser's view, until it is; when none is clear and the way away is behind,
// a slow step straight back (hospital_crowd seed 12, lost facing a wall 11 cm off with a box on one
// side and people on the other, stood 280 s); else the turn stays as asked. The safety monitor
// decides either way.
#pragma once

#include "control/clear_motion.hpp"
#include "control/twist.hpp"

namespace pp::control {

struct RoomToTurnConfig {
  double look = kTurnLook;    // rad of the turn that must be clear
  double step_speed = 0.1;    // m/s of the step away
  double step_check = 0.1;    // m of the step that must be clear
  double blind_angle = 1.75;  // rad: the step stays within the laser's view (but for straight back)
};

// The turn (robot frame) when it is clear, the same turn the other way when that is, else the step.
// Anything that is not a turn in place is returned unchanged.
Twist room_to_turn(const Twist& turn, const ClearMotion& clear, const RoomToTurnConfig& config = {}) noexcept;

}  // namespace pp::control
