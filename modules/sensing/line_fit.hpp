// Total-least-squares line fitting in the (r, alpha) form  x cos(alpha) + y sin(alpha) = r, r >= 0.
// Fits work on accumulated moments, so two fitted sets merge by adding their moments.
#pragma once

#include <cmath>

#include "core/geometry.hpp"

namespace pp::sensing {

struct LineMoments {
  double n = 0.0;
  double sx = 0.0, sy = 0.0;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;

  void add(Vec2 p) noexcept {
    n += 1.0;
    sx += p.x;
    sy += p.y;
    sxx += p.x * p.x;
    syy += p.y * p.y;
    sxy += p.x * p.y;
  }
  void merge(const LineMoments& o) noexcept {
    n += o.n;
    sx += o.sx;
    sy += o.sy;
    sxx += o.sxx;
    syy += o.syy;
    sxy += o.sxy;
  }
};

struct LineFit {
  bool ok = false;     // false for fewer than 2 points or coincident points
  double r = 0.0;      // distance of the line from the origin (m), >= 0
  double alpha = 0.0;  // direction of the line's normal from the origin, (-pi, pi]
  double rms = 0.0;    // root-mean-square perpendicular residual (m)
};

// The line minimising the sum of squared perpendicular distances of the accumulated points.
LineFit fit_line(const LineMoments& m) noexcept;

// Signed distance of p from the line (positive on the far side from the origin).
inline double line_distance(double r, double alpha, Vec2 p) noexcept {
  return p.x * std::cos(alpha) + p.y * std::sin(alpha) - r;
}
// Orthogonal projection of p onto the line.
inline Vec2 project_onto_line(double r, double alpha, Vec2 p) noexcept {
  const double d = line_distance(r, alpha, p);
  return {p.x - d * std::cos(alpha), p.y - d * std::sin(alpha)};
}

}  // namespace pp::sensing
