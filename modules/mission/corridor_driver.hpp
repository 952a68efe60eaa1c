// Drives through the exit corridor on its centre line (holonomic: translates along the corridor at
// a fixed heading) and stops once the whole robot is more than 3 m in (the rule), while still
// between the corridor's walls: beyond its open end the laser may see nothing at all, which the
// safety monitor rightly treats as blindness. Narrow corridors are passed sideways: the footprint
// is 0.4 m wide but only 0.2 m deep, and a 0.5 m corridor leaves 5 cm a side head-on.
// A bend (a wall across the way ahead, one side open beside it) starts a new leg at the bend's
// middle, 90 degrees round, at the same heading: a head-on leg goes on sideways, a sideways one
// head-on (or sideways one turns a quarter in the bend's square where going on head-on
// would mean backing up). After a bend the drive ends where the side walls end (the open end) or
// stop_travel into the leg, whichever comes first.
#pragma once

#include "core/geometry.hpp"
#include "mission/twist.hpp"
#include "sensing/scan_points.hpp"

namespace pp::mission {

struct CorridorParams {
  double speed = 0.30;                 // m/s along the corridor
  double lateral_gain = 1.5;           // 1/s on the offset from the centre line
  double max_lateral = 0.20;           // m/s
  double heading_gain = 1.5;           // 1/s
  double max_turn = 1.0;               // rad/s
  double sideways_below_width = 0.60;  // m: narrower corridors are passed sideways (head-on: 10 cm a side at 0.6 m)
  // m past the entrance where the robot stops: its rear (0.2 m behind the centre at most) is then
  // 3.3 m in, and corridors are at least 3.5 m long, so the walls are still in sight.
  double stop_travel = 3.5;
  double min_travel = 3.3;       // m: something ahead this far in ends the drive early
  double correction_gain = 0.3;  // share of each scan's wall evidence applied to the centre line
  double front_stop = 0.30;      // m: something this close ahead stops forward motion
};

class CorridorDriver {
 public:
  explicit CorridorDriver(const CorridorParams& params = {}) : p_(params) {}

  // entrance_mid and direction (unit, into the corridor) in the odometry frame. heading_offset is
  // the robot heading relative to the corridor direction (0 head-on, +-pi/2 sideways).
  void start(Vec2 entrance_mid, Vec2 direction, double width, double heading_offset) noexcept;
  // Picks the heading offset for a corridor of `width` entered from `robot_heading` (odometry).
  double heading_offset_for(double width, double corridor_heading, double robot_heading) const noexcept;

  Twist step(const sensing::ScanPoints& scan, const Pose2& odom) noexcept;

  bool finished() const noexcept { return finished_; }
  double progress() const noexcept { return travel_ + s_; }  // m along the centre line since the entrance
  int bends() const noexcept { return bends_; }
  bool sideways() const noexcept { return heading_offset_ != 0.0; }
  double offset() const noexcept { return t_; }  // m left of the centre line
  double width() const noexcept { return width_; }
  Pose2 axis() const noexcept;  // odometry frame
  const CorridorParams& params() const noexcept { return p_; }

 private:
  // Starts the next leg if the robot stands in a bend's square: `wall_s` is the wall across the way
  // ahead (corridor frame).
  bool take_bend(const sensing::ScanPoints& scan, const Pose2& odom, double wall_s) noexcept;
  void correct_centre_line(const sensing::ScanPoints& scan, const Pose2& odom, double wall_s) noexcept;
  // psi: the robot's heading in the corridor frame; ahead: free length in its lane.
  Twist command(double psi, double ahead) noexcept;

  CorridorParams p_;
  Vec2 origin_;
  Vec2 dir_{1.0, 0.0};
  double width_ = 1.0;
  double heading_offset_ = 0.0;
  double s_ = 0.0;
  double t_ = 0.0;
  double travel_ = 0.0;    // m along earlier legs
  double fit_from_ = 0.1;  // m into the leg where side walls may be fitted (past the bend's corner)
  int bends_ = 0;
  bool turning_ = false;  // the quarter turn in a bend's square
  bool finished_ = false;
};

}  // namespace pp::mission
