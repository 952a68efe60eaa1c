// The map as the localizer sees it, precomputed once: per cell the distance to the nearest map
// segment (walls, cabinets and doors, since a door may be closed) and that segment's index, so a
// point can be scored by table look-up (filter) or by its exact distance to the segment
// (refinement); plus the free cells where the robot can stand, for uniform sampling.
// Static segments enter the field only if reachable space borders them: walls ~0.2 m thick are
// drawn as two faces, and the far face can never be hit from inside.
//
// Doors: the field measures the distance to the nearest of static segments and door segments.
// A closed door then explains the beams that hit it, and an open door costs nothing either: the
// beams pass through the doorway and end on static walls, which the field explains as usual.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "localization/localization_params.hpp"
#include "map/map.hpp"

namespace pp::localization {

class LikelihoodField {
 public:
  static constexpr uint16_t kFarMm = 65535;

  // static_segments: walls and cabinet sides; door_segments: every door's outline.
  LikelihoodField(const std::vector<Segment>& static_segments, const std::vector<Segment>& door_segments,
                  const map::Bounds& bounds, const std::optional<map::Polygon>& start_area,
                  const LocalizationParams& params);

  int rows() const noexcept { return rows_; }
  int cols() const noexcept { return cols_; }
  double resolution() const noexcept { return resolution_; }
  double origin_x() const noexcept { return origin_x_; }
  double origin_y() const noexcept { return origin_y_; }

  // Cell index of a point, or -1 outside the field.
  int cell(double x, double y) const noexcept {
    const double fx = (x - origin_x_) * inv_resolution_;
    const double fy = (y - origin_y_) * inv_resolution_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < cols_ && fy < rows_)) return -1;
    return static_cast<int>(fy) * cols_ + static_cast<int>(fx);
  }
  // Distance (mm, rounded, kFarMm when unknown) from the cell centre to the nearest segment.
  uint16_t distance_mm(int cell) const noexcept { return distance_mm_[static_cast<size_t>(cell)]; }
  const uint16_t* distance_mm_data() const noexcept { return distance_mm_.data(); }
  // The same distances in steps of kCoarseStepMm, saturated at 255: a quarter of the memory
  // traffic for the filter's per-particle look-ups.
  static constexpr double kCoarseStepMm = 4.0;
  const uint8_t* distance_coarse_data() const noexcept { return distance_coarse_.data(); }
  // Exact distance from p to the segment nearest to p's cell; returns false when p is outside
  // the field or farther than the band from every segment. closest receives the nearest point.
  bool exact_distance(Vec2 p, double& distance, Vec2& closest) const noexcept;

  // Free cells (reachable from the start area, clear of static walls); cell indices.
  const std::vector<int32_t>& free_cells() const noexcept { return free_cells_; }
  Vec2 cell_corner(int32_t cell) const noexcept {
    const int32_t col = cell % cols_, row = cell / cols_;
    return {origin_x_ + col * resolution_, origin_y_ + row * resolution_};
  }
  // True when the point lies in a free cell.
  bool is_free(double x, double y) const noexcept {
    const int c = cell(x, y);
    return c >= 0 && free_mask_[static_cast<size_t>(c)] != 0;
  }

  const std::vector<Segment>& segments() const noexcept { return segments_; }

  // The first static wall cell (doors excluded: they may be open) on the straight line from
  // `from` to `to`, or -1. Walks every cell the line touches (4-connected), so it cannot slip
  // diagonally through a rasterised wall. Leaving the field ends the walk (-1).
  int first_wall_cell(Vec2 from, Vec2 to) const noexcept;
  bool crosses_wall(Vec2 from, Vec2 to) const noexcept { return first_wall_cell(from, to) >= 0; }
  // Index into segments() of the visible face nearest to the cell (within the band), or -1.
  int nearest_segment(int cell) const noexcept { return nearest_[static_cast<size_t>(cell)]; }
  // Static faces kept in the field (those bordering reachable space); doors follow them.
  size_t visible_static_segments() const noexcept { return visible_static_; }

 private:
  std::vector<Segment> segments_;  // visible static faces first, then doors
  size_t visible_static_ = 0;
  double origin_x_ = 0.0, origin_y_ = 0.0, resolution_ = 0.02, inv_resolution_ = 50.0;
  int rows_ = 0, cols_ = 0;
  std::vector<uint16_t> distance_mm_;
  std::vector<uint8_t> distance_coarse_;
  std::vector<int32_t> nearest_;  // segment index, -1 beyond the band
  std::vector<uint8_t> free_mask_;
  std::vector<uint8_t> wall_mask_;  // 1 on rasterised static segments
  std::vector<int32_t> free_cells_;
};

// Every door's outline segments (map::door_segments of each door).
std::vector<Segment> all_door_segments(const map::Map& map);

}  // namespace pp::localization
