// Exit detection from the laser alone: the exit corridor shows up as a break in a room wall
// (sensing's split-and-merge lines) with free space (long ranges or no return) behind it. The far
// edge of the break is either the start of the next collinear piece of that wall, or, for a
// corridor flush with a room corner, the point where the perpendicular wall (which runs on as the
// corridor's side) crosses the wall's line.
#pragma once

#include "core/geometry.hpp"
#include "sensing/line_extractor.hpp"
#include "sensing/lines.hpp"
#include "sensing/scan_points.hpp"

namespace pp::mission {

struct Gap {
  Vec2 a;  // entrance edge on the left of `direction` (robot frame)
  Vec2 b;  // entrance edge on the right
  Vec2 mid;
  Vec2 direction;  // unit, perpendicular to the wall line, pointing away from the robot
  double width = 0.0;
  double depth = 0.0;  // m: deepest free evidence behind the line (10 m for no return)
  // m: how far behind the entrance line (perpendicular) the beams through the opening's middle
  // reach (10 m for no return): an alcove shows its back wall, an exit more than a body length.
  double reach = 0.0;
  int free_beams = 0;  // beams through the gap that show free space behind the line
  int beams = 0;       // beams between the two edges
};

// Line extraction tuned for exits: never merge across a break as wide as the narrowest exit.
inline sensing::LineParams gap_line_params() noexcept {
  sensing::LineParams p;
  p.merge_gap = 0.30;
  return p;
}

struct GapParams {
  double min_width = 0.40;  // m (rules: 0.5-1.5 m, with margin)
  double max_width = 1.80;
  double collinear_angle = 0.10;   // rad between the two wall pieces
  double collinear_offset = 0.10;  // m of each piece's ends from the other's line
  double min_depth = 0.40;         // m behind the line for a beam to count as free
  int min_free_beams = 3;
  double min_free_fraction = 0.2;
  double occlusion_tolerance = 0.08;      // m: a point this far in front of the line blocks the gap
  double min_piece_length = 0.25;         // m: each side of the gap must be a real piece of wall
  double corner_piece_length = 0.60;      // m: in the corner case, the room wall's piece (a box's face is 0.4 m)
  double perpendicular_tolerance = 0.15;  // rad: the corner case's side wall is this square
  double on_line_tolerance = 0.05;        // m: a point this close to the line inside the opening ...
  double edge_margin = 0.10;              // m: ... and this far from both edges is wall, not opening
  double side_margin = 0.15;              // m: the crossing may lie this far beyond the side wall's seen end
  sensing::LineParams lines = gap_line_params();
};

// How far behind the line e1-e2 (perpendicular, away from the robot at the origin) the beams that
// cross it at least `margin` inside both ends reach; a beam that crosses it without a return counts
// as 10 m. 0 when no beam crosses there.
double reach_behind(const sensing::ScanPoints& scan, Vec2 e1, Vec2 e2, double margin) noexcept;

// Finds the gaps between collinear pieces of `lines` (extracted from `scan`), up to max_out.
int find_gaps(const sensing::ScanPoints& scan, const sensing::Lines& lines, const GapParams& params, Gap* out,
              int max_out) noexcept;

// A reusable detector holding its scratch space; find_exit picks the best gap (most free beams).
class GapDetector {
 public:
  static constexpr int kMaxGaps = 8;

  explicit GapDetector(const GapParams& params = {}) : params_(params), extractor_(params.lines) {}
  // Every gap in the scan (gap(i), i < the count returned).
  int detect(const sensing::ScanPoints& scan) noexcept;
  bool find_exit(const sensing::ScanPoints& scan, Gap& best) noexcept;
  int gap_count() const noexcept { return gap_count_; }
  const Gap& gap(int i) const noexcept { return gaps_[i]; }
  const sensing::Lines& lines() const noexcept { return lines_; }
  const GapParams& params() const noexcept { return params_; }

 private:
  GapParams params_;
  sensing::LineExtractor extractor_;
  sensing::Lines lines_;
  Gap gaps_[kMaxGaps];
  int gap_count_ = 0;
};

}  // namespace pp::mission
