// Ray intersection primitives for the laser: distance along a ray (origin o, unit direction d)
// to the first contact with a segment or a disc, +inf when the ray misses.
#pragma once

#include <cmath>

#include "core/geometry.hpp"

namespace pp::sim {

// A ray parallel to the segment never hits it (a beam grazing a wall sees the walls it ends on).
inline double ray_segment(Vec2 o, Vec2 d, Vec2 a, Vec2 e /* b - a */) noexcept {
  const double denom = cross(d, e);
  if (denom == 0.0) return INFINITY;
  const Vec2 ao = a - o;
  const double t = cross(ao, e) / denom;
  const double u = cross(ao, d) / denom;
  return (t >= 0.0 && u >= 0.0 && u <= 1.0) ? t : INFINITY;
}

inline double ray_segment(Vec2 o, Vec2 d, const Segment& s) noexcept { return ray_segment(o, d, s.a, s.b - s.a); }

// A ray starting inside the disc hits it at 0.
inline double ray_disc(Vec2 o, Vec2 d, Vec2 c, double r) noexcept {
  const Vec2 f = o - c;
  const double b = dot(f, d);
  const double cc = dot(f, f) - r * r;
  if (cc <= 0.0) return 0.0;
  const double disc = b * b - cc;
  if (disc < 0.0 || b > 0.0) return INFINITY;
  return -b - std::sqrt(disc);
}

}  // namespace pp::sim
