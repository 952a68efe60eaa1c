// Gap (exit) detection: a break of corridor width in a wall line, with free space behind it.
#include "mission/gap_detector.hpp"

#include <algorithm>
#include <cmath>

namespace pp::mission {

namespace {

double line_offset(Vec2 p, Vec2 origin, Vec2 dir) noexcept { return cross(dir, p - origin); }

// Distance along the beam at `angle` to the infinite line through p0 with direction u; <= 0 when
// the beam runs away from or along the line.
double beam_to_line(double angle, Vec2 p0, Vec2 u) noexcept {
  const Vec2 d{std::cos(angle), std::sin(angle)};
  const double den = cross(d, u);
  if (std::fabs(den) < 1e-9) return -1.0;
  return cross(p0, u) / den;
}

struct Coverage {
  bool ok = false;
  double angle_min = 0.0;
  double angle_max = 0.0;
  double increment = 0.0;
};

// The scan's angular coverage, recovered from its valid points (beam i at angle_min + i * inc).
Coverage coverage_of(const sensing::ScanPoints& scan) noexcept {
  Coverage c;
  if (scan.count < 2 || scan.beams < 2) return c;
  const sensing::ScanPoint& f = scan.items[0];
  const sensing::ScanPoint& l = scan.items[scan.count - 1];
  if (l.beam == f.beam) return c;
  c.increment = (l.angle - f.angle) / static_cast<double>(l.beam - f.beam);
  c.angle_min = f.angle - f.beam * c.increment;
  c.angle_max = c.angle_min + (scan.beams - 1) * c.increment;
  c.ok = c.increment > 0.0;
  return c;
}

// Judges the opening e1-e2 by every beam between the two edges: valid ones must reach behind the
// line (enough of them well behind it), missing ones (no return) are free by definition, and no
// piece of wall may lie on the line inside the opening (that is a wall with a gap next to it, not
// an opening of this width).
bool evaluate(const sensing::ScanPoints& scan, const Coverage& cov, Vec2 e1, Vec2 e2, const GapParams& params,
              Gap& g) noexcept {
  const double width = norm(e2 - e1);
  if (width < params.min_width || width > params.max_width) return false;
  const double a1 = std::atan2(e1.y, e1.x), a2 = std::atan2(e2.y, e2.x);
  const double lo = std::min(a1, a2), hi = std::max(a1, a2);
  if (hi - lo > kPi || lo < cov.angle_min - 1e-6 || hi > cov.angle_max + 1e-6) return false;
  const Vec2 u = (1.0 / width) * (e2 - e1);
  int valid = 0, free_beams = 0, on_line = 0;
  double depth = 0.0;
  for (uint32_t k = 0; k < scan.count; ++k) {
    const sensing::ScanPoint& sp = scan.items[k];
    if (sp.angle <= lo || sp.angle >= hi) continue;
    ++valid;
    const double r_line = beam_to_line(sp.angle, e1, u);
    if (r_line <= 0.0) continue;
    const double behind = sp.range - r_line;
    if (behind < -params.occlusion_tolerance) return false;
    if (behind < params.on_line_tolerance) {
      const double along = dot(sp.p - e1, u);
      if (along > params.edge_margin && along < width - params.edge_margin) ++on_line;
    }
    if (behind >= params.min_depth) ++free_beams;
    depth = std::max(depth, behind);
  }
  const int beams = std::max(0, static_cast<int>(std::lround((hi - lo) / cov.increment)) - 1);
  const int missing = beams - valid;
  if (missing > 0) {
    free_beams += missing;
    depth = 10.0;
  }
  if (on_line >= 3) return false;
  if (free_beams < params.min_free_beams || free_beams < params.min_free_fraction * beams) return false;
  g.mid = 0.5 * (e1 + e2);
  Vec2 n{-u.y, u.x};
  if (dot(n, g.mid) < 0.0) n = -1.0 * n;
  g.direction = n;
  if (cross(n, e1 - g.mid) > 0.0) {
    g.a = e1;
    g.b = e2;
  } else {
    g.a = e2;
    g.b = e1;
  }
  g.width = width;
  g.depth = depth;
  g.reach = reach_behind(scan, e1, e2, params.edge_margin);
  g.free_beams = free_beams;
  g.beams = std::max(beams, valid);
  return true;
}

bool already_found(const Gap* gaps, int count, const Gap& g) noexcept {
  for (int i = 0; i < count; ++i)
    if (norm(gaps[i].mid - g.mid) < 0.2) return true;
  return false;
}

}  // namespace

double reach_behind(const sensing::ScanPoints& scan, Vec2 e1, Vec2 e2, double margin) noexcept {
  const double width = norm(e2 - e1);
  const Coverage cov = coverage_of(scan);
  if (!cov.ok || width < 2.0 * margin + 1e-6) return 0.0;
  const Vec2 u = (1.0 / width) * (e2 - e1);
  Vec2 n{-u.y, u.x};
  if (dot(n, e1) < 0.0) n = -1.0 * n;
  const Vec2 m1 = e1 + margin * u, m2 = e2 - margin * u;
  const double a1 = std::atan2(m1.y, m1.x), a2 = std::atan2(m2.y, m2.x);
  const double lo = std::max(std::min(a1, a2), cov.angle_min), hi = std::min(std::max(a1, a2), cov.angle_max);
  if (hi <= lo || std::max(a1, a2) - std::min(a1, a2) > kPi) return 0.0;
  int valid = 0;
  double reach = 0.0;
  for (uint32_t k = 0; k < scan.count; ++k) {
    const sensing::ScanPoint& sp = scan.items[k];
    if (sp.angle <= lo || sp.angle >= hi) continue;
    ++valid;
    reach = std::max(reach, dot(sp.p - e1, n));
  }
  const int beams = static_cast<int>(std::lround((hi - lo) / cov.increment));
  if (beams - valid >= 2) return 10.0;  // beams through the opening that returned nothing
  return reach;
}

int find_gaps(const sensing::ScanPoints& scan, const sensing::Lines& lines, const GapParams& params, Gap* out,
              int max_out) noexcept {
  const Coverage cov = coverage_of(scan);
  if (!cov.ok) return 0;
  const int n_lines = static_cast<int>(lines.count);
  int count = 0;
  // Collinear pieces of one wall with a break between them.
  for (int i = 0; i < n_lines && count < max_out; ++i) {
    const sensing::Line& li = lines.items[i];
    if (li.length() < params.min_piece_length) continue;
    const Vec2 ui = (1.0 / li.length()) * (li.b - li.a);
    for (int j = i + 1; j < n_lines && count < max_out; ++j) {
      const sensing::Line& lj = lines.items[j];
      if (lj.length() < params.min_piece_length) continue;
      const Vec2 uj = (1.0 / lj.length()) * (lj.b - lj.a);
      if (std::fabs(cross(ui, uj)) > std::sin(params.collinear_angle)) continue;
      if (std::fabs(line_offset(lj.a, li.a, ui)) > params.collinear_offset ||
          std::fabs(line_offset(lj.b, li.a, ui)) > params.collinear_offset ||
          std::fabs(line_offset(li.a, lj.a, uj)) > params.collinear_offset ||
          std::fabs(line_offset(li.b, lj.a, uj)) > params.collinear_offset)
        continue;
      // In scan order the break lies between the last point of i and the first point of j; the
      // pieces must not overlap along the line (that is one wall seen twice).
      const Vec2 e1 = li.b, e2 = lj.a;
      const double width = norm(e2 - e1);
      if (width < 1e-6) continue;
      const Vec2 u = (1.0 / width) * (e2 - e1);
      if (dot(li.a - e1, u) > 0.05 || dot(lj.b - e2, u) < -0.05) continue;
      Gap g;
      if (evaluate(scan, cov, e1, e2, params, g) && !already_found(out, count, g)) out[count++] = g;
    }
  }
  // A wall piece whose line, past one of its ends, meets a perpendicular wall: the corridor is flush
  // with the room's corner and its far side continues the perpendicular wall.
  const double min_sin = std::cos(params.perpendicular_tolerance);
  for (int i = 0; i < n_lines && count < max_out; ++i) {
    const sensing::Line& li = lines.items[i];
    if (li.length() < params.corner_piece_length) continue;
    const Vec2 ui = (1.0 / li.length()) * (li.b - li.a);
    for (int end = 0; end < 2 && count < max_out; ++end) {
      const Vec2 e = end == 0 ? li.a : li.b;
      const Vec2 beyond = end == 0 ? -1.0 * ui : ui;
      for (int j = 0; j < n_lines && count < max_out; ++j) {
        if (j == i) continue;
        const sensing::Line& lj = lines.items[j];
        const double len_j = lj.length();
        if (len_j < 0.15) continue;
        const Vec2 uj = (1.0 / len_j) * (lj.b - lj.a);
        const double s = cross(ui, uj);
        if (std::fabs(s) < min_sin) continue;
        // Where lj's line crosses li's line: e + t * beyond.
        const double t = cross(lj.a - e, uj) / cross(beyond, uj);
        if (t < params.min_width || t > params.max_width) continue;
        const Vec2 x = e + t * beyond;
        const double along_j = dot(x - lj.a, uj);
        if (along_j < -params.side_margin || along_j > len_j + params.side_margin) continue;
        Gap g;
        if (evaluate(scan, cov, e, x, params, g) && !already_found(out, count, g)) out[count++] = g;
      }
    }
  }
  return count;
}

int GapDetector::detect(const sensing::ScanPoints& scan) noexcept {
  extractor_.extract(scan, lines_);
  gap_count_ = find_gaps(scan, lines_, params_, gaps_, kMaxGaps);
  return gap_count_;
}

bool GapDetector::find_exit(const sensing::ScanPoints& scan, Gap& best) noexcept {
  detect(scan);
  int best_i = -1;
  for (int i = 0; i < gap_count_; ++i)
    if (best_i < 0 || gaps_[i].free_beams > gaps_[best_i].free_beams) best_i = i;
  if (best_i < 0) return false;
  best = gaps_[best_i];
  return true;
}

}  // namespace pp::mission
