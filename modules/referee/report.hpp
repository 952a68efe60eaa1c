// A run's verdict as the referee writes it (issue 3 "report JSON"). Every number comes from ground
// truth; NaN means "not measured" (written as null). wall_time_s is the only field that differs
// between two runs of the same scenario and seed: determinism checks compare to_json(report,
// false), which writes it as null.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace pp::referee {

struct Visit {
  int cabinet = -1;              // as announced
  double t = 0.0;                // s, simulated
  bool in_square = false;        // robot centre inside the cabinet's visit square
  double heading_err_rad = NAN;  // robot heading minus the heading facing the cabinet, wrapped
  // Extras beyond the list:
  bool facing = false;    // |heading_err_rad| <= 10 degrees
  bool accepted = false;  // the next requested cabinet, in its square and facing it
  std::string text;       // what the robot said
};

// Something the robot said that claims no arrival (e.g. "Pico ready", "Next cabinet 1"): recorded,
// never judged.
struct Talk {
  double t = 0.0;  // s, simulated
  std::string text;
};

// One contact onset. kind: "robot" when the robot was moving towards what it touched, "struck"
// when it stood still or was moving away (something ran into it).
struct Contact {
  double t = 0.0;                // s, simulated
  std::string object;            // wall (cabinets included), door, box, actor, person, or unknown
  double robot_speed_mps = 0.0;  // the robot's true speed then
  std::string kind;
  Pose2 pose;  // the robot's true pose then
};

struct LocalizationStats {
  uint64_t samples = 0;  // estimates compared (those from the first converged one on)
  bool converged = false;
  double convergence_time_s = NAN;
  double rmse_m = NAN;
  double max_err_m = NAN;
  double rmse_heading_rad = NAN;
  // After the first convergence, the longest time the estimate was not converged or more than
  // kLostError off the truth: how long a recovery (e.g. from a kidnapping) took.
  double longest_lost_s = 0.0;
};

struct Report {
  std::string mission;  // hospital | escape | drive
  bool success = false;
  std::vector<int> cabinets_requested;
  std::vector<int> cabinets_visited;  // announced cabinets that were valid visits (square + facing)
  std::vector<Visit> visits;          // every arrival claim, judged
  std::vector<Talk> talk;             // everything else the robot said
  double sim_time_s = 0.0;            // time of the last observation
  double wall_time_s = NAN;           // not deterministic
  int collisions = 0;                 // contact onsets
  int collisions_robot = 0;           // of those, the robot moving into something
  int collisions_struck = 0;          // of those, something moving into the robot
  std::vector<Contact> contacts;      // each onset (the first kMaxContacts)
  double min_clearance_m = NAN;
  double max_speed_mps = 0.0;
  double max_turn_rps = 0.0;
  double longest_idle_s = 0.0;  // longest time without sensible movement (until the mission was done)
  LocalizationStats localization;
  // Extras beyond the list:
  double first_collision_t = NAN;  // s
  double min_clearance_t = NAN;    // s: when the clearance was smallest
  Pose2 min_clearance_pose;        // the true pose then
  double mission_done_t = NAN;     // s: escape crossed / last requested cabinet accepted
  double time_limit_s = NAN;
  std::vector<std::string> failures;  // why success is false, one line each
};

}  // namespace pp::referee
