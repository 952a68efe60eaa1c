// Door state from scan points (see door_monitor.hpp).
#include "obstacles/door_monitor.hpp"

#include <cmath>

namespace pp::obstacles {

bool inside_polygon(const std::vector<Segment>& sides, Vec2 p) noexcept {
  bool in = false;
  for (const Segment& s : sides) {
    const bool a_above = s.a.y > p.y, b_above = s.b.y > p.y;
    if (a_above == b_above) continue;
    const double x = s.a.x + (p.y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y);
    if (x > p.x) in = !in;
  }
  return in;
}

double squared_distance(Vec2 p, const Segment& s) noexcept {
  const Vec2 d = s.b - s.a;
  const double l2 = dot(d, d);
  double t = l2 > 0.0 ? dot(p - s.a, d) / l2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const Vec2 r = p - (s.a + t * d);
  return dot(r, r);
}

bool segments_cross(Vec2 p1, Vec2 p2, Vec2 q1, Vec2 q2) noexcept {
  const Vec2 d = p2 - p1, e = q2 - q1;
  const double den = cross(d, e);
  if (std::fabs(den) < 1e-12) return false;
  const double t = cross(q1 - p1, e) / den;
  const double u = cross(q1 - p1, d) / den;
  return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}

DoorGeometry make_door_geometry(const std::vector<Segment>& outline, double end_margin) {
  DoorGeometry g;
  g.outline = outline;
  if (outline.empty()) return g;
  Vec2 sum;
  for (const Segment& s : outline) sum = sum + s.a;
  const double n = static_cast<double>(outline.size());
  g.centre = (1.0 / n) * sum;
  // Principal axis of the corners: the doorway runs along the door's long side.
  double cxx = 0.0, cyy = 0.0, cxy = 0.0;
  for (const Segment& s : outline) {
    const Vec2 d = s.a - g.centre;
    cxx += d.x * d.x;
    cyy += d.y * d.y;
    cxy += d.x * d.y;
    g.radius = std::fmax(g.radius, std::fmax(norm(s.a - g.centre), norm(s.b - g.centre)));
  }
  const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
  const Vec2 axis{std::cos(angle), std::sin(angle)}, across{-axis.y, axis.x};
  double lo = 0.0, hi = 0.0, thick = 0.0;
  for (const Segment& s : outline) {
    for (const Vec2 p : {s.a, s.b}) {
      const double along = dot(p - g.centre, axis);
      lo = std::fmin(lo, along);
      hi = std::fmax(hi, along);
      thick = std::fmax(thick, std::fabs(dot(p - g.centre, across)));
    }
  }
  lo += end_margin;
  hi -= end_margin;
  if (hi < lo) lo = hi = 0.5 * (lo + hi);
  g.doorway = {g.centre + lo * axis, g.centre + hi * axis};
  g.half_thickness = thick;
  return g;
}

DoorMonitor::DoorMonitor(const map::Map& map, const DoorParams& params) : params_(params) {
  const int n = static_cast<int>(map.doors.size());
  for (int i = 0; i < n; ++i) doors_.push_back(make_door_geometry(map::door_segments(map, i), params.end_margin));
  states_.assign(doors_.size(), DoorState::kUnknown);
  hits_.assign(doors_.size(), 0);
  passes_.assign(doors_.size(), 0);
}

DoorState DoorMonitor::state(int door) const noexcept {
  if (door < 0 || door >= door_count()) return DoorState::kUnknown;
  return states_[static_cast<std::size_t>(door)];
}

void DoorMonitor::reset() noexcept {
  for (auto& s : states_) s = DoorState::kUnknown;
}

void DoorMonitor::begin(Vec2 sensor) noexcept {
  sensor_ = sensor;
  for (auto& h : hits_) h = 0;
  for (auto& p : passes_) p = 0;
}

bool DoorMonitor::observe(Vec2 point, double static_distance) noexcept {
  bool on_any_door = false;
  const double tol = params_.tolerance, tol2 = tol * tol;
  const Vec2 d = point - sensor_;
  const double range2 = dot(d, d);
  for (std::size_t i = 0; i < doors_.size(); ++i) {
    const DoorGeometry& g = doors_[i];
    const Vec2 from_centre = point - g.centre;
    const double near_radius = g.radius + tol;
    if (dot(from_centre, from_centre) <= near_radius * near_radius) {
      double d2 = tol2 * 4.0;
      for (const Segment& s : g.outline) d2 = std::fmin(d2, squared_distance(point, s));
      if (d2 <= tol2 || inside_polygon(g.outline, point)) {
        on_any_door = true;
        // Where the door meets the walls, the points belong to the walls and say nothing of the door.
        if (static_distance > tol) ++hits_[i];
        continue;
      }
    }
    // A beam to a point beyond the door that crosses the doorway: the doorway is open. Cheap
    // rejection first: the beam must pass within the door's radius of its centre.
    const Vec2 e = g.centre - sensor_;
    const double c = cross(d, e);
    if (c * c > g.radius * g.radius * range2) continue;
    if (segments_cross(sensor_, point, g.doorway.a, g.doorway.b)) ++passes_[i];
  }
  return on_any_door;
}

void DoorMonitor::finish() noexcept {
  for (std::size_t i = 0; i < doors_.size(); ++i) {
    if (hits_[i] >= params_.min_hits) {
      states_[i] = DoorState::kClosed;
    } else if (passes_[i] >= params_.min_passes) {
      states_[i] = DoorState::kOpen;
    }
  }
}

}  // namespace pp::obstacles
