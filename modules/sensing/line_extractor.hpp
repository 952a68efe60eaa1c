// Split-and-merge line extraction on one scan's points: breaks the points into runs at range
// discontinuities and gaps, splits each run recursively at its farthest point from the end-to-end
// chord, fits every piece by total least squares, then merges collinear neighbours: similar
// (r, alpha), or the shorter piece's end points on the longer one's line (a short piece's angle is
// too noisy to compare), and the gap between them at most merge_gap. A merge that would leave an rms
// residual above split_distance is refused.
#pragma once

#include <cstdint>

#include "sensing/line_fit.hpp"
#include "sensing/lines.hpp"
#include "sensing/scan_points.hpp"

namespace pp::sensing {

struct LineParams {
  double split_distance = 0.03;  // m: a point farther from the chord splits the piece
  double break_distance = 0.25;  // m between consecutive points: a discontinuity
  uint32_t break_beams = 5;      // more consecutive invalid beams than this: a gap
  uint32_t min_points = 10;      // fewer points: no line
  double min_length = 0.10;      // m: shorter pieces are dropped (before merging)
  double merge_dr = 0.05;        // m: |r1 - r2| below this ...
  double merge_dalpha = 0.05;    // rad: ... and |alpha1 - alpha2| below this merge neighbours ...
  double merge_gap = 0.40;       // m: ... if the gap between their facing endpoints is at most this
};

class LineExtractor {
 public:
  explicit LineExtractor(const LineParams& params = {}) noexcept;

  void extract(const ScanPoints& points, Lines& out) noexcept;

  const LineParams& params() const noexcept { return params_; }

 private:
  struct Piece {
    uint32_t first;
    uint32_t last;
  };
  struct Candidate {
    LineMoments moments;
    LineFit fit;
    uint32_t first;
    uint32_t last;
  };
  static constexpr uint32_t kMaxPieces = ScanPoints::kCapacity;

  void split_run(const ScanPoints& pts, uint32_t first, uint32_t last) noexcept;
  void emit_piece(const ScanPoints& pts, uint32_t first, uint32_t last) noexcept;
  bool collinear(const Candidate& a, const Candidate& b, const ScanPoints& pts) const noexcept;

  LineParams params_;
  Piece stack_[kMaxPieces];
  uint32_t stack_size_ = 0;
  Candidate candidates_[kMaxPieces];
  uint32_t candidate_count_ = 0;
};

}  // namespace pp::sensing
