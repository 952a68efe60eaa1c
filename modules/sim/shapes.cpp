// Exact footprint geometry. Everything is done in the box's local frame, where the box is
// axis-aligned: segment overlap is a Liang-Barsky clip, distances between convex polygons are the
// minimum over vertex-to-other-polygon distances once overlap is excluded.
#include "sim/shapes.hpp"

#include <algorithm>
#include <cmath>

namespace pp::sim {
namespace {

double local_point_distance(const LocalBox& b, Vec2 p) noexcept {
  const double dx = std::max({b.min_x - p.x, 0.0, p.x - b.max_x});
  const double dy = std::max({b.min_y - p.y, 0.0, p.y - b.max_y});
  return std::hypot(dx, dy);
}

// Liang-Barsky: does the segment p0-p1 meet the closed box?
bool local_segment_overlaps(const LocalBox& b, Vec2 p0, Vec2 p1) noexcept {
  const Vec2 d = p1 - p0;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {p0.x - b.min_x, b.max_x - p0.x, p0.y - b.min_y, b.max_y - p0.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
  }
  return t0 <= t1;
}

double local_segment_distance(const LocalBox& b, Vec2 p0, Vec2 p1) noexcept {
  if (local_segment_overlaps(b, p0, p1)) return 0.0;
  double best = std::min(local_point_distance(b, p0), local_point_distance(b, p1));
  const Segment s{p0, p1};
  const Vec2 c[4] = {{b.min_x, b.min_y}, {b.max_x, b.min_y}, {b.max_x, b.max_y}, {b.min_x, b.max_y}};
  for (const Vec2& k : c) best = std::min(best, distance(k, s));
  return best;
}

// Separating-axis test between two convex quadrilaterals given by their corners.
bool quads_overlap(const std::array<Vec2, 4>& a, const std::array<Vec2, 4>& b) noexcept {
  const std::array<Vec2, 4>* polys[2] = {&a, &b};
  for (const auto* poly : polys) {
    for (int i = 0; i < 4; ++i) {
      const Vec2 e = (*poly)[(i + 1) % 4] - (*poly)[i];
      const Vec2 axis{-e.y, e.x};
      double amin = dot(axis, a[0]), amax = amin, bmin = dot(axis, b[0]), bmax = bmin;
      for (int k = 1; k < 4; ++k) {
        const double pa = dot(axis, a[k]), pb = dot(axis, b[k]);
        amin = std::min(amin, pa), amax = std::max(amax, pa);
        bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

LocalBox rect_box(const Rect& r) noexcept { return {-0.5 * r.length, 0.5 * r.length, -0.5 * r.width, 0.5 * r.width}; }

}  // namespace

std::array<Vec2, 4> corners(const Pose2& pose, const LocalBox& b) noexcept {
  return {transform(pose, {b.min_x, b.min_y}), transform(pose, {b.max_x, b.min_y}), transform(pose, {b.max_x, b.max_y}),
          transform(pose, {b.min_x, b.max_y})};
}

std::array<Vec2, 4> corners(const Rect& r) noexcept { return corners(r.pose, rect_box(r)); }

std::array<Segment, 4> sides(const Rect& r) noexcept {
  const auto c = corners(r);
  return {Segment{c[0], c[1]}, Segment{c[1], c[2]}, Segment{c[2], c[3]}, Segment{c[3], c[0]}};
}

double bounding_radius(const LocalBox& b) noexcept {
  const double x = std::max(std::abs(b.min_x), std::abs(b.max_x));
  const double y = std::max(std::abs(b.min_y), std::abs(b.max_y));
  return std::hypot(x, y);
}

PlacedBox::PlacedBox(const Pose2& p, const LocalBox& b) noexcept
    : pose(p), box(b), c(std::cos(p.theta)), s(std::sin(p.theta)) {}

double box_point_distance(const Pose2& pose, const LocalBox& box, Vec2 p) noexcept {
  const PlacedBox b(pose, box);
  return local_point_distance(box, b.to_local(p));
}

double box_segment_distance(const PlacedBox& b, const Segment& s) noexcept {
  return local_segment_distance(b.box, b.to_local(s.a), b.to_local(s.b));
}

bool box_overlaps_segment(const PlacedBox& b, const Segment& s) noexcept {
  return local_segment_overlaps(b.box, b.to_local(s.a), b.to_local(s.b));
}

bool box_overlaps_disc(const PlacedBox& b, const Disc& d) noexcept {
  return local_point_distance(b.box, b.to_local(d.centre)) <= d.radius;
}

double box_segment_distance(const Pose2& pose, const LocalBox& box, const Segment& s) noexcept {
  return box_segment_distance(PlacedBox(pose, box), s);
}

bool box_overlaps_segment(const Pose2& pose, const LocalBox& box, const Segment& s) noexcept {
  return box_overlaps_segment(PlacedBox(pose, box), s);
}

bool box_overlaps_rect(const Pose2& pose, const LocalBox& box, const Rect& r) noexcept {
  return quads_overlap(corners(pose, box), corners(r));
}

double box_rect_distance(const Pose2& pose, const LocalBox& box, const Rect& r) noexcept {
  if (box_overlaps_rect(pose, box, r)) return 0.0;
  double best = INFINITY;
  for (const Segment& s : sides(r)) best = std::min(best, box_segment_distance(pose, box, s));
  return best;
}

double box_disc_distance(const Pose2& pose, const LocalBox& box, const Disc& d) noexcept {
  return std::max(0.0, box_point_distance(pose, box, d.centre) - d.radius);
}

bool box_overlaps_disc(const Pose2& pose, const LocalBox& box, const Disc& d) noexcept {
  return box_overlaps_disc(PlacedBox(pose, box), d);
}

}  // namespace pp::sim
