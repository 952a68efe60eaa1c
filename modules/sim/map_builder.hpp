// Builds a map::Map in code, with the derived cabinet data a loaded map has, for tests and
// benchmarks that need known geometry (real maps come from map::load_map). Polygons are given by
// their corners in order; a cabinet's first side (corners[0] -> corners[1]) is its front.
#pragma once

#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "map/map.hpp"

namespace pp::sim {

class MapBuilder {
 public:
  MapBuilder& wall(Vec2 a, Vec2 b);
  // Walls along a closed polygon (the corners, last back to first).
  MapBuilder& walls_around(const std::vector<Vec2>& corners);
  // An axis-aligned rectangle outline [min_x, max_x] x [min_y, max_y] as four walls.
  MapBuilder& room(double min_x, double min_y, double max_x, double max_y);
  // A wall of thickness t between a and b, given by its outline (as real walls are in the maps).
  MapBuilder& thick_wall(Vec2 a, Vec2 b, double thickness);
  MapBuilder& cabinet(const std::vector<Vec2>& corners);
  MapBuilder& door(const std::vector<Vec2>& corners);
  MapBuilder& start_area(const std::vector<Vec2>& corners);
  // Every derived field filled: cabinet centre, front_mid, outward, front_length, target; bounds.
  map::Map build(const std::string& source = "(built in code)") const;

 private:
  int point(Vec2 p);
  map::Polygon polygon(const std::vector<Vec2>& corners);

  std::vector<Vec2> points_;
  std::vector<Segment> walls_;
  std::vector<map::Polygon> cabinets_;
  std::vector<map::Polygon> doors_;
  std::vector<map::Polygon> start_area_;
};

}  // namespace pp::sim
