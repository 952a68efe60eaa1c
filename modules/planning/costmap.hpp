// The planning costmap: a static layer (walls, cabinets), a door layer whose doors can be closed or
// opened, and an obstacle layer (laser endpoints, tracked obstacles, keep-out discs) that clears
// along laser beams and fades when not re-observed. update() combines them and inflates.
//
// Building it from a map (map.hpp):
//   Costmap cm(map::rasterize(map, 0.05, 0.5, false), config);
//   for (int d = 0; d < int(map.doors.size()); ++d) cm.add_door(map::door_segments(map, d));
//   cm.update(now);
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "map/map.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/obstacles.hpp"
#include "planning/distance_transform.hpp"
#include "planning/grid_spec.hpp"

namespace pp::planning {

// Cell costs after update(). Below kLethal the robot centre may be there (0 = free, far from
// anything); kLethal: too close to an obstacle for any heading; kOccupied: an obstacle cell.
constexpr uint8_t kFree = 0;
constexpr uint8_t kMaxInflated = 252;
constexpr uint8_t kLethal = 253;
constexpr uint8_t kOccupied = 254;

struct CostmapConfig {
  // Robot centre closer than this to an obstacle cannot be there: the footprint's inscribed
  // half-width (0.10 m) plus the 5 cm stop distance.
  double lethal_radius = 0.15;
  // Within the circumscribed radius (half-diagonal 0.224 + 0.05) only some headings fit; cost is
  // high there but finite, so doors 0.5 m wide stay passable (sideways if needed).
  double circumscribed_radius = 0.274;
  // The cost falls to 0 at this distance: half-diagonal + the preferred 20 cm wall clearance.
  double preferred_radius = 0.45;
  // A laser mark neither re-observed nor seen through for this long fades. Cells in view are
  // cleared by ray tracing at once; this only forgets what is out of view (boxes behind the robot).
  double obstacle_decay_s = 30.0;
  double tracked_decay_s = 2.0;  // marks from msgs::Obstacles (re-sent every cycle)
  bool mark_dynamic = false;     // put dynamic tracked obstacles in the layer (the local planner avoids them anyway)
  // Without mark_dynamic, laser endpoints this far beyond a dynamic object's half-diagonal are that
  // object too: neither marked nor evidence of a closed door (a person walking through a doorway
  // would otherwise close it and leave a 30 s trail across the hallway that blocks every route).
  double dynamic_margin = 0.15;
  double mark_range = 4.0;         // laser endpoints farther than this are not marked
  double clear_range = 6.0;        // ray-trace clearing reaches at most this far
  bool clear_on_no_return = true;  // a beam with no return clears up to clear_range
  // An endpoint this close to a static cell is the known map itself, not an obstacle (localization
  // noise would otherwise narrow every corridor by a cell).
  double static_explained_radius = 0.10;
  // Door state from the laser: per scan, this many beams ending in a door (away from its jambs) with
  // at least twice as many as pass through its doorway closes the door; the converse opens it.
  bool infer_doors = true;
  int door_min_beams = 4;
};

class Costmap {
 public:
  // An empty grid (no static cells): for tests and for building the static layer by hand.
  Costmap(const GridSpec& spec, const CostmapConfig& config = {});
  // Static layer from the map's raster (1 = occupied).
  Costmap(const map::Raster& raster, const CostmapConfig& config = {});

  const GridSpec& spec() const noexcept { return spec_; }
  const CostmapConfig& config() const noexcept { return config_; }
  int rows() const noexcept { return spec_.rows; }
  int cols() const noexcept { return spec_.cols; }

  // Static layer (start-up): set cells or rasterise segments, then update().
  void set_static(int row, int col, bool occupied);
  void add_static_segment(const Segment& s);

  // Doors: the outline polygon's cells and interior. Returns the door's index (0, 1, ...).
  int add_door(const std::vector<Segment>& outline);
  int door_count() const noexcept { return static_cast<int>(doors_.size()); }
  void set_door_closed(int door, bool closed) noexcept;
  bool door_closed(int door) const noexcept;
  // Reopens every closed door and returns how many: for when there is no route with them closed.
  // A door is closed on evidence that may not last (a blocked route's guess, or a person in the
  // doorway the tracker did not take for one), and the robot sees a door only from in front of it;
  // the laser closes it again when it looks. Call update() afterwards.
  int reopen_doors() noexcept;
  // The door with a cell within radius of p (nearest first), or -1.
  int door_near(Vec2 p, double radius) const noexcept;
  // The door a cell belongs to, or -1.
  int door_at(int row, int col) const noexcept;

  // Obstacle layer. The laser is at the base centre; laser_pose is that pose in the map frame.
  // moving: the tracked obstacles (map frame) whose dynamic ones are left out (see dynamic_margin).
  void mark_scan(const Pose2& laser_pose, const msgs::LaserScan& scan, double now_s,
                 const msgs::Obstacles* moving = nullptr) noexcept;
  void mark_obstacles(const msgs::Obstacles& obstacles, double now_s) noexcept;
  // A virtual obstacle (e.g. a blocked corridor segment) kept until until_s.
  void mark_disc(Vec2 centre, double radius, double until_s) noexcept;
  void clear_obstacles() noexcept;
  bool obstacle_marked(int row, int col, double now_s) const noexcept;

  // Combines the layers as of now_s and recomputes the inflation. Call after changes.
  void update(double now_s) noexcept;

  // Queries (as of the last update). Outside the grid counts as occupied.
  uint8_t cost(int row, int col) const noexcept;
  uint8_t cost_at(Vec2 p) const noexcept;
  const uint8_t* cost_data() const noexcept { return cost_.data(); }  // row-major, rows*cols
  // Distance (m) from the cell centre to the nearest occupied cell's edge, 0 when occupied.
  double clearance(int row, int col) const noexcept;
  double clearance_at(Vec2 p) const noexcept;
  // True when walls, cabinets or a closed door occupy the cell (ignores the obstacle layer).
  bool static_occupied(int row, int col) const noexcept;
  // Centres of occupied cells within radius of centre (map frame); returns how many were written.
  // obstacles_only: no wall or cabinet cells (obstacle-layer cells and closed doors only).
  uint32_t collect_occupied(Vec2 centre, double radius, Vec2* out, uint32_t max,
                            bool obstacles_only = false) const noexcept;

 private:
  struct Door {
    bool closed = false;
    int cells = 0;
    int hits = 0;    // beams ending in the door during the current scan (not on its jambs)
    int passes = 0;  // beams crossing its long axis
    Segment axis;    // the doorway's long axis
  };
  void init();
  void refresh_static() noexcept;
  void clear_ray(Vec2 from, Vec2 to, int skip_index) noexcept;
  void count_passes(Vec2 from, Vec2 to, int hit_door) noexcept;
  void mark_box(double cx, double cy, double half_x, double half_y, double until_s) noexcept;
  uint8_t cost_from_clearance(double d) const noexcept;

  GridSpec spec_;
  CostmapConfig config_;
  std::vector<uint8_t> static_;
  std::vector<int16_t> door_id_;  // -1: no door
  std::vector<Door> doors_;
  std::vector<double> expiry_;      // obstacle layer: occupied while expiry > now
  std::vector<float> static_dist_;  // m, to the nearest static cell (explains laser endpoints)
  std::vector<uint8_t> occupied_;   // combined, as of the last update
  std::vector<float> dist_sq_;      // EDT output (cells^2)
  std::vector<float> clearance_;    // m
  std::vector<uint8_t> cost_;
  int marks_[msgs::LaserScan::kMaxBeams];  // endpoint cells of the scan being marked
  DistanceTransform edt_;
  bool static_dirty_ = true;
};

}  // namespace pp::planning
