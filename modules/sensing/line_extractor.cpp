// Split-and-merge line extraction (see line_extractor.hpp).
#include "sensing/line_extractor.hpp"

#include <cmath>

namespace pp::sensing {

LineExtractor::LineExtractor(const LineParams& params) noexcept : params_(params) {}

void LineExtractor::extract(const ScanPoints& pts, Lines& out) noexcept {
  out.stamp_ns = pts.stamp_ns;
  out.count = 0;
  out.truncated = false;
  candidate_count_ = 0;
  const uint32_t n = pts.count < ScanPoints::kCapacity ? pts.count : ScanPoints::kCapacity;
  if (n == 0) return;

  // Runs of consecutive points without a range discontinuity or a gap of missing beams.
  uint32_t run_first = 0;
  const double break2 = params_.break_distance * params_.break_distance;
  for (uint32_t i = 1; i <= n; ++i) {
    bool breaks = i == n;
    if (!breaks) {
      const ScanPoint& p = pts.items[i - 1];
      const ScanPoint& q = pts.items[i];
      const Vec2 step = q.p - p.p;
      breaks = q.beam - p.beam > params_.break_beams + 1 || dot(step, step) > break2;
    }
    if (breaks) {
      split_run(pts, run_first, i - 1);
      run_first = i;
    }
  }

  // Merge collinear neighbours (in scan order), in place over the candidates.
  uint32_t kept = 0;
  for (uint32_t c = 0; c < candidate_count_; ++c) {
    if (kept > 0 && collinear(candidates_[kept - 1], candidates_[c], pts)) {
      Candidate merged = candidates_[kept - 1];
      merged.moments.merge(candidates_[c].moments);
      merged.fit = fit_line(merged.moments);
      if (merged.fit.ok && merged.fit.rms <= params_.split_distance) {
        merged.last = candidates_[c].last;
        candidates_[kept - 1] = merged;
        continue;
      }
    }
    candidates_[kept++] = candidates_[c];
  }

  for (uint32_t c = 0; c < kept; ++c) {
    const Candidate& cand = candidates_[c];
    Line line;
    line.r = cand.fit.r;
    line.alpha = cand.fit.alpha;
    line.a = project_onto_line(line.r, line.alpha, pts.items[cand.first].p);
    line.b = project_onto_line(line.r, line.alpha, pts.items[cand.last].p);
    line.first = cand.first;
    line.last = cand.last;
    line.points = static_cast<uint32_t>(std::lround(cand.moments.n));
    line.rms = cand.fit.rms;
    if (line.length() < params_.min_length) continue;
    if (out.count == Lines::kCapacity) {
      out.truncated = true;
      break;
    }
    out.items[out.count++] = line;
  }
}

void LineExtractor::split_run(const ScanPoints& pts, uint32_t first, uint32_t last) noexcept {
  stack_size_ = 0;
  stack_[stack_size_++] = {first, last};
  while (stack_size_ > 0) {
    const Piece piece = stack_[--stack_size_];
    if (piece.last - piece.first + 1 < params_.min_points) continue;
    // Farthest point from the chord between the piece's end points.
    const Vec2 a = pts.items[piece.first].p;
    const Vec2 chord = pts.items[piece.last].p - a;
    const double chord_length = norm(chord);
    double worst = -1.0;
    uint32_t worst_index = piece.first;
    for (uint32_t k = piece.first + 1; k < piece.last; ++k) {
      const Vec2 d = pts.items[k].p - a;
      const double dist = chord_length > 1e-9 ? std::fabs(cross(chord, d)) / chord_length : norm(d);
      if (dist > worst) {
        worst = dist;
        worst_index = k;
      }
    }
    if (worst > params_.split_distance && stack_size_ + 2 <= kMaxPieces) {
      // The split point (a corner) ends both pieces. Right first so the left is processed first
      // and the candidates stay in scan order.
      stack_[stack_size_++] = {worst_index, piece.last};
      stack_[stack_size_++] = {piece.first, worst_index};
      continue;
    }
    emit_piece(pts, piece.first, piece.last);
  }
}

void LineExtractor::emit_piece(const ScanPoints& pts, uint32_t first, uint32_t last) noexcept {
  if (candidate_count_ == kMaxPieces) return;
  Candidate& c = candidates_[candidate_count_];
  c.moments = LineMoments{};
  for (uint32_t k = first; k <= last; ++k) c.moments.add(pts.items[k].p);
  c.fit = fit_line(c.moments);
  if (!c.fit.ok) return;
  // Short pieces (a pole, a table leg) are dropped before merging, so the wall pieces on both sides
  // of such an occluder become neighbours and merge.
  const Vec2 a = project_onto_line(c.fit.r, c.fit.alpha, pts.items[first].p);
  const Vec2 b = project_onto_line(c.fit.r, c.fit.alpha, pts.items[last].p);
  if (norm(b - a) < params_.min_length) return;
  c.first = first;
  c.last = last;
  ++candidate_count_;
}

bool LineExtractor::collinear(const Candidate& a, const Candidate& b, const ScanPoints& pts) const noexcept {
  const double gap = norm(pts.items[b.first].p - pts.items[a.last].p);
  if (gap > params_.merge_gap) return false;
  // (r, alpha) and (-r, alpha + pi) are the same line; compare in both forms.
  const double dalpha = std::fabs(wrap_angle(a.fit.alpha - b.fit.alpha));
  if (std::fabs(a.fit.r - b.fit.r) < params_.merge_dr && dalpha < params_.merge_dalpha) return true;
  const double dalpha_flipped = std::fabs(wrap_angle(a.fit.alpha - b.fit.alpha - kPi));
  if (std::fabs(a.fit.r + b.fit.r) < params_.merge_dr && dalpha_flipped < params_.merge_dalpha) return true;
  // A short piece has a noisy angle (a few points near a corner that the split left over): it is
  // collinear when its end points lie on the longer piece's line.
  const double na = a.moments.n, nb = b.moments.n;
  const Candidate& shorter = na < nb ? a : b;
  const Candidate& longer = na < nb ? b : a;
  const Vec2 p = project_onto_line(shorter.fit.r, shorter.fit.alpha, pts.items[shorter.first].p);
  const Vec2 q = project_onto_line(shorter.fit.r, shorter.fit.alpha, pts.items[shorter.last].p);
  return std::fabs(line_distance(longer.fit.r, longer.fit.alpha, p)) <= params_.split_distance &&
         std::fabs(line_distance(longer.fit.r, longer.fit.alpha, q)) <= params_.split_distance;
}

}  // namespace pp::sensing
