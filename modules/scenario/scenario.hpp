// A scenario: one run's world and mission (README "Scenario format"). Loaded from YAML and
// validated; an invalid scenario is an Error naming the file and the key.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/result.hpp"

namespace pp::scenario {

enum class Mission { hospital, escape, drive };

// The physical ranges of a scenario's numbers (README "Scenario format"), checked by the loader:
// a value beyond them is a typo, and would overflow or mislead the simulator (times become int64
// nanoseconds, which hold about 9.2e9 s; a box of 1e300 m covers everything).
constexpr double kMaxTimeS = 1e6;                   // s: time_limit_s, start_s, *_from_s, to_s (11.6 days)
constexpr double kMaxObjectSizeM = 10.0;            // m: length and width of boxes and actors
constexpr double kMaxPersonRadiusM = 2.0;           // m
constexpr double kMaxSpeedMps = 5.0;                // m/s: actors and people (10 times the robot's)
constexpr double kMaxDistanceM = 200.0;             // m: trigger_radius, close_within_m (the map extent)
constexpr double kMaxAngleRad = 6.283185307179586;  // rad: every theta in [-2 pi, 2 pi]
constexpr double kMaxMagnitude = 1000.0;            // a fault's magnitude, in [-1000, 1000]

struct Box {            // an unknown static obstacle
  Pose2 pose;           // centre and orientation, map frame
  double length = 0.4;  // along the box's x
  double width = 0.4;
};

struct Actor {  // the original simulator's moving object
  double length = 0.3;
  double width = 0.3;
  double velocity = 0.5;        // m/s
  double trigger_radius = 1.0;  // starts when the robot centre comes within this distance
  bool repeat = false;          // shuttle back and forth
  Pose2 init_pose;
  Pose2 final_pose;
};

struct Person {  // a walking person: a disc following waypoints in a loop
  double radius = 0.2;
  double velocity = 0.5;
  double start_s = 0.0;
  std::vector<Vec2> waypoints;
};

struct DoorEvent {
  int index = 0;                        // map door index
  std::optional<double> closed_from_s;  // closed from then on
  std::optional<double> open_from_s;    // open from then on (a door closed at start opens)
  bool closed_at_start = false;
  // Closes for good the first time the robot's centre comes this close to the door: a door that
  // shuts in front of a robot on its way through it.
  std::optional<double> close_within_m;
};

enum class FaultKind {
  laser_dropout,
  frozen_scan,
  bad_ranges,
  odom_jump,
  wheel_slip,
  controller_stall,
  controller_kill,
  absurd_command,
  person_in_front,
  box_in_path,
  clock_jump,
  kidnap,
};

struct Fault {
  FaultKind kind = FaultKind::laser_dropout;
  double from_s = 0.0;
  double to_s = 0.0;
  double magnitude = 0.0;  // kind-specific (jump size m, slip factor, NaN fraction...)
};

struct Scenario {
  std::string source;         // the file, for messages
  std::string map_path;       // resolved absolute path
  std::string map_side_path;  // a grid map's side file (cabinets, doors, start area), resolved; or empty
  Mission mission = Mission::hospital;
  std::vector<int> cabinets;           // hospital visit order
  bool random_start = false;           // uniform in start_area, any heading (drawn from seed)
  Pose2 start;                         // map frame (when not random)
  std::optional<Segment> finish_line;  // escape
  double time_limit_s = 600.0;
  uint64_t seed = 1;
  std::vector<Box> boxes;
  std::vector<Actor> actors;
  std::vector<Person> people;
  std::vector<DoorEvent> doors;
  std::vector<Fault> faults;
};

// Parses scenario YAML text; relative map paths resolve against `scenario_dir`, then `maps_dir`.
Result<Scenario> parse_scenario(const std::string& yaml_text, const std::string& source,
                                const std::string& scenario_dir, const std::string& maps_dir);
Result<Scenario> load_scenario(const std::string& path, const std::string& maps_dir);

// A seed as written in a scenario or given with --seed: digits only, 0 to 2^64-1.
std::optional<uint64_t> parse_seed(const std::string& text);

// "hospital", "escape", "drive": the names used in scenario files and reports.
std::string mission_name(Mission mission);
// The fault kind's name as written in scenario files ("laser_dropout", ...).
std::string fault_kind_name(FaultKind kind);

// A scenario file for an escape room (e.g. one made by map::generate_escape_room): `map_ref` is
// written as the map key as given (relative to the scenario's folder, or to maps/). Numbers are
// written so that they read back to the same doubles.
// The escape scenario for a room of `room_map` (e.g. made by map::generate_escape_room): the robot
// starts at `start`, the referee judges against `finish_line`. `source` names it in messages.
Scenario escape_scenario(const std::string& source, const std::string& map_path, const Segment& finish_line,
                         const Pose2& start, uint64_t seed, double time_limit_s = 300.0);

// `boxes` (e.g. map::generate_cluttered_room's) are written as the scenario's boxes.
std::string escape_scenario_yaml(const std::string& map_ref, const Segment& finish_line, const Pose2& start,
                                 uint64_t seed, double time_limit_s = 300.0, const std::vector<Box>& boxes = {});

}  // namespace pp::scenario
