// Door state from the scan: a door is closed when scan points lie on it (in its outline, away from
// the static walls it meets), open when beams pass through its doorway to something beyond it, and
// keeps its last state while the scan says neither (out of view).
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "map/map.hpp"

namespace pp::obstacles {

enum class DoorState : uint8_t { kUnknown, kOpen, kClosed };

struct DoorParams {
  double tolerance = 0.10;   // m: a point this close to the door outline is on the door
  uint32_t min_hits = 5;     // points on the door in one scan: closed
  uint32_t min_passes = 5;   // beams through the doorway in one scan (and too few hits): open
  double end_margin = 0.05;  // m: the doorway segment is shortened by this at both ends (the jambs)
};

// Geometry of one door, derived once from its outline polygon.
struct DoorGeometry {
  std::vector<Segment> outline;
  Vec2 centre;
  double radius = 0.0;  // of a circle around the outline (for cheap rejection)
  Segment doorway;      // the outline's long axis through its centre, shortened by end_margin
  double half_thickness = 0.0;
};

DoorGeometry make_door_geometry(const std::vector<Segment>& outline, double end_margin);

// Per scan: begin(), then observe() for every valid point, then finish().
class DoorMonitor {
 public:
  DoorMonitor() = default;
  DoorMonitor(const map::Map& map, const DoorParams& params);

  int door_count() const noexcept { return static_cast<int>(doors_.size()); }
  DoorState state(int door) const noexcept;
  const DoorGeometry& geometry(int door) const noexcept { return doors_[static_cast<std::size_t>(door)]; }

  void begin(Vec2 sensor) noexcept;
  // `static_distance`: the point's distance to the static map (walls, cabinets). Returns true when
  // the point lies on a door outline (whatever the door's state), so it is explained by the map.
  bool observe(Vec2 point, double static_distance) noexcept;
  void finish() noexcept;
  void reset() noexcept;

  uint32_t hits(int door) const noexcept { return hits_[static_cast<std::size_t>(door)]; }
  uint32_t passes(int door) const noexcept { return passes_[static_cast<std::size_t>(door)]; }

 private:
  DoorParams params_;
  std::vector<DoorGeometry> doors_;
  std::vector<DoorState> states_;
  std::vector<uint32_t> hits_;    // this scan
  std::vector<uint32_t> passes_;  // this scan
  Vec2 sensor_;
};

// Whether p is inside the closed polygon given by its sides (even-odd rule).
bool inside_polygon(const std::vector<Segment>& sides, Vec2 p) noexcept;
// Squared distance from p to segment s (no square root, for per-point loops).
double squared_distance(Vec2 p, const Segment& s) noexcept;
// Whether segments p1-p2 and q1-q2 cross.
bool segments_cross(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) noexcept;

}  // namespace pp::obstacles
