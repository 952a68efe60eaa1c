// The derived cabinet data follows map.hpp: outward is the front's normal pointing away from the
// cabinet's centre, the target is the centre of the square in front of the front, facing it.
#include "sim/map_builder.hpp"

#include <algorithm>
#include <cmath>

namespace pp::sim {

int MapBuilder::point(Vec2 p) {
  points_.push_back(p);
  return static_cast<int>(points_.size()) - 1;
}

map::Polygon MapBuilder::polygon(const std::vector<Vec2>& c) {
  map::Polygon poly;
  for (size_t i = 0; i < c.size(); ++i) {
    point(c[i]);
    poly.sides.push_back(Segment{c[i], c[(i + 1) % c.size()]});
  }
  return poly;
}

MapBuilder& MapBuilder::wall(Vec2 a, Vec2 b) {
  point(a);
  point(b);
  walls_.push_back(Segment{a, b});
  return *this;
}

MapBuilder& MapBuilder::walls_around(const std::vector<Vec2>& c) {
  for (size_t i = 0; i < c.size(); ++i) wall(c[i], c[(i + 1) % c.size()]);
  return *this;
}

MapBuilder& MapBuilder::room(double min_x, double min_y, double max_x, double max_y) {
  return walls_around({{min_x, min_y}, {max_x, min_y}, {max_x, max_y}, {min_x, max_y}});
}

MapBuilder& MapBuilder::thick_wall(Vec2 a, Vec2 b, double t) {
  const Vec2 d = b - a;
  const double l = norm(d);
  if (l <= 0.0) return *this;
  const Vec2 n = (0.5 * t / l) * Vec2{-d.y, d.x};
  return walls_around({a - n, b - n, b + n, a + n});
}

MapBuilder& MapBuilder::cabinet(const std::vector<Vec2>& c) {
  cabinets_.push_back(polygon(c));
  return *this;
}

MapBuilder& MapBuilder::door(const std::vector<Vec2>& c) {
  doors_.push_back(polygon(c));
  return *this;
}

MapBuilder& MapBuilder::start_area(const std::vector<Vec2>& c) {
  start_area_.assign(1, polygon(c));
  return *this;
}

map::Map MapBuilder::build(const std::string& source) const {
  map::Map m;
  m.source = source;
  m.points = points_;
  m.walls = walls_;
  m.doors = doors_;
  if (!start_area_.empty()) m.start_area = start_area_[0];
  for (size_t i = 0; i < cabinets_.size(); ++i) {
    map::Cabinet cab;
    cab.index = static_cast<int>(i);
    cab.shape = cabinets_[i];
    Vec2 c{};
    for (const Segment& s : cab.shape.sides) c = c + s.a;
    cab.centre = (1.0 / cab.shape.sides.size()) * c;
    const Segment& front = cab.shape.sides[0];
    cab.front_mid = 0.5 * (front.a + front.b);
    cab.front_length = length(front);
    const Vec2 d = (1.0 / cab.front_length) * (front.b - front.a);
    Vec2 n{-d.y, d.x};
    if (dot(n, cab.front_mid - cab.centre) < 0.0) n = -1.0 * n;
    cab.outward = n;
    const Vec2 t = cab.front_mid + (0.5 * cab.front_length) * n;
    cab.target = Pose2{t.x, t.y, std::atan2(-n.y, -n.x)};
    m.cabinets.push_back(cab);
  }
  if (!points_.empty()) {
    m.bounds = {points_[0].x, points_[0].y, points_[0].x, points_[0].y};
    for (const Vec2& p : points_) {
      m.bounds.min_x = std::min(m.bounds.min_x, p.x);
      m.bounds.min_y = std::min(m.bounds.min_y, p.y);
      m.bounds.max_x = std::max(m.bounds.max_x, p.x);
      m.bounds.max_y = std::max(m.bounds.max_y, p.y);
    }
  }
  return m;
}

}  // namespace pp::sim
