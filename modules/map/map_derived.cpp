// What every module derives from a loaded map: cabinet geometry and visit squares, and the map's
// solid segments. Computed once at load time; the per-cycle users only read the results.
#include <cmath>

#include "map/map.hpp"

namespace pp::map {

std::vector<Vec2> corners(const Polygon& polygon) {
  std::vector<Vec2> out;
  out.reserve(polygon.sides.size());
  for (const Segment& s : polygon.sides) out.push_back(s.a);
  return out;
}

double signed_area(const Polygon& polygon) {
  double twice = 0.0;
  for (const Segment& s : polygon.sides) twice += cross(s.a, s.b);
  return 0.5 * twice;
}

Cabinet make_cabinet(int index, const Polygon& shape) {
  Cabinet c;
  c.index = index;
  c.shape = shape;
  const std::vector<Vec2> pts = corners(shape);
  for (const Vec2& p : pts) c.centre = c.centre + p;
  if (!pts.empty()) c.centre = (1.0 / static_cast<double>(pts.size())) * c.centre;
  if (shape.sides.empty()) return c;
  const Segment& front = shape.sides[0];
  c.front_mid = 0.5 * (front.a + front.b);
  c.front_length = length(front);
  // The front's normal on the outside of the polygon: for counter-clockwise corners the outside
  // is to the right of each side. This is well defined for any shape, unlike centre->front_mid,
  // which it equals for a rectangle; the centre only breaks a tie for a degenerate polygon.
  const Vec2 d = (1.0 / c.front_length) * (front.b - front.a);
  const Vec2 right{d.y, -d.x};
  const double area = signed_area(shape);
  if (area > 0.0) {
    c.outward = right;
  } else if (area < 0.0) {
    c.outward = -1.0 * right;
  } else {
    c.outward = dot(right, c.front_mid - c.centre) >= 0.0 ? right : -1.0 * right;
  }
  const Vec2 t = c.front_mid + (0.5 * c.front_length) * c.outward;
  c.target = {t.x, t.y, std::atan2(-c.outward.y, -c.outward.x)};
  return c;
}

bool in_visit_square(const Cabinet& cabinet, Vec2 p) {
  const Vec2 r = p - cabinet.front_mid;
  const double along = dot(r, cabinet.outward);
  const Vec2 tangent{-cabinet.outward.y, cabinet.outward.x};
  const double across = dot(r, tangent);
  const double half = 0.5 * cabinet.front_length;
  return along >= 0.0 && along <= cabinet.front_length && across >= -half && across <= half;
}

std::vector<Vec2> visit_square(const Cabinet& cabinet) {
  if (cabinet.shape.sides.empty()) return {};
  const Segment& front = cabinet.shape.sides[0];
  const Vec2 out = cabinet.front_length * cabinet.outward;
  return {front.a, front.b, front.b + out, front.a + out};
}

std::vector<Segment> door_segments(const Map& map, int door_index) {
  if (door_index < 0 || door_index >= static_cast<int>(map.doors.size())) return {};
  return map.doors[static_cast<std::size_t>(door_index)].sides;
}

}  // namespace pp::map
