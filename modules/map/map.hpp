// The known map in the course's JSON format (pico-facts.md) and the data every module derives from
// it. Loading validates everything: a malformed file is an Error naming the key and index.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/result.hpp"

namespace pp::map {

// A closed polygon given as segments (first segment first, in file order).
struct Polygon {
  std::vector<Segment> sides;
};

struct Cabinet {
  int index = 0;
  Polygon shape;          // shape.sides[0] is the front
  Vec2 centre;            // mean of the polygon's corners
  Vec2 front_mid;         // midpoint of the front segment
  Vec2 outward;           // unit vector from the cabinet out through its front
  double front_length = 0.0;
  // The visit target: centre of the square in front of the front segment (side = front length),
  // heading facing the cabinet (opposite to outward).
  Pose2 target;
};

struct Bounds {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
};

struct Map {
  std::string source;              // file the map came from (for messages)
  std::vector<Vec2> points;
  std::vector<Segment> walls;
  std::vector<Cabinet> cabinets;
  std::vector<Polygon> doors;      // each door as its outline polygon
  std::optional<Polygon> start_area;
  Bounds bounds;                   // of every point
};

// Parses map JSON text; `source` names it in error messages.
Result<Map> parse_map(const std::string& json_text, const std::string& source);
// Reads and parses a file.
Result<Map> load_map(const std::string& path);

// True when p is inside the cabinet's visit square (the square in front of its front segment).
bool in_visit_square(const Cabinet& cabinet, Vec2 p);

// Every segment that is solid in the static map: walls and cabinet sides (doors excluded).
std::vector<Segment> static_segments(const Map& map);
// Door outlines as segments (solid only while the door is closed).
std::vector<Segment> door_segments(const Map& map, int door_index);

// An occupancy raster of the static map. Cell (row, col) covers
// x in [origin_x + col*res, +res), y in [origin_y + row*res, +res). 1 = occupied, 0 = free.
struct Raster {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 0.05;
  int rows = 0;
  int cols = 0;
  std::vector<unsigned char> cells;  // row-major
};
// Rasterises every static segment (and, if include_doors, every door) with a margin of `padding_m`
// around the map bounds.
Raster rasterize(const Map& map, double resolution_m, double padding_m, bool include_doors);

}  // namespace pp::map
