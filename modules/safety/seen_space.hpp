// Where the laser (or the robot's own body) has been: the cells of a fine grid around the robot that have
// been seen, so the safety monitor can tell space it knows from space it has never looked at. The laser
// is blind behind the robot; there the monitor lets the footprint move only into seen cells (obstacles
// seen there are remembered separately, as exact points). A cell is seen when a beam passed through it
// or ended in it, or when the footprint covered its centre. The grid is toroidal in a fixed frame (the
// odometry frame): it never shifts, a cell far from the robot is simply forgotten when a near one
// takes its slot. Fixed size; no allocation after construction.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "msgs/laser_scan.hpp"
#include "safety/footprint_sweep.hpp"

namespace pp::safety {

struct SeenSpaceConfig {
  double cell = 0.02;       // m
  uint32_t side = 192;      // cells per side of the toroidal window (3.84 m at 0.02 m)
  double ray_radius = 1.5;  // m: beams mark cells up to this far (the window must hold twice this)
};

class SeenSpace {
 public:
  explicit SeenSpace(const SeenSpaceConfig& config = {});

  void clear() noexcept;

  // Marks the cells along each beam of the scan taken at laser_pose, up to and including the cell of
  // its return (a "no return", 0 or beyond range_max, marks up to ray_radius). NaN beams and beams below
  // range_min mark nothing. Beams are thinned so that neighbours stay within a cell at ray_radius.
  void mark_scan(const Pose2& laser_pose, const msgs::LaserScan& scan) noexcept;
  // Marks the cells whose centres lie inside the footprint at pose (where the robot's body is).
  void mark_footprint(const Footprint& footprint, const Pose2& pose) noexcept;

  bool seen(Vec2 p) const noexcept;

  // Appends to out[*count..max) the centres (robot frame of `pose`) of the unseen cells whose centres
  // lie within radius of the robot and at |bearing| > min_bearing (> pi/2). Returns how many were added.
  uint32_t append_unseen(const Pose2& pose, double radius, double min_bearing, Vec2* out, uint32_t* count,
                         uint32_t max) const noexcept;

 private:
  struct Key {
    int32_t x;
    int32_t y;
  };
  int32_t index_of(double v) const noexcept;
  std::size_t slot_of(int32_t ix, int32_t iy) const noexcept;
  void mark(int32_t ix, int32_t iy) noexcept;
  bool seen_index(int32_t ix, int32_t iy) const noexcept;

  SeenSpaceConfig config_;
  std::vector<Key> slots_;  // side * side; a slot holds the one cell of its residue class seen last
};

}  // namespace pp::safety
