// The known map in the course's JSON format (pico-facts.md) and the data every module derives from
// it. Loading validates everything: a malformed file is an Error naming the key and index.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/result.hpp"
#include "map/occupancy_grid.hpp"

namespace pp::map {

// A closed polygon given as segments (first segment first, in file order). The loader orients the
// sides so that each one ends where the next begins (the file may give either direction per pair).
struct Polygon {
  std::vector<Segment> sides;
};

struct Cabinet {
  int index = 0;
  Polygon shape;   // shape.sides[0] is the front
  Vec2 centre;     // mean of the polygon's corners
  Vec2 front_mid;  // midpoint of the front segment
  Vec2 outward;    // unit vector from the cabinet out through its front: the front's normal
                   // on the polygon's outside (equal to centre->front_mid for a rectangle)
  double front_length = 0.0;
  // The visit target: centre of the square in front of the front segment (side = front length),
  // heading facing the cabinet (opposite to outward).
  Pose2 target;
};

struct Bounds {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
};

struct Map {
  std::string source;  // file the map came from (for messages)
  std::vector<Vec2> points;
  std::vector<Segment> walls;
  std::vector<Cabinet> cabinets;
  std::vector<Polygon> doors;  // each door as its outline polygon
  std::optional<Polygon> start_area;
  Bounds bounds;  // of every point (a grid map: of the image)
  // A grid map (map_server YAML + image, grid_map.hpp): its walls are grid_outline(*grid), its
  // cabinets, doors and start area come from the side file. The cabinets are drawn in the image,
  // so they are not added to the walls again (static_segments).
  std::optional<OccupancyGrid> grid;
};

// The map extent: every point within |x|, |y| <= kMaxMapCoordinate (a 200 m square around the
// origin; the hospital is 7 m across). It bounds every raster built from a map (the likelihood
// field, the costmap), so a stray point far away is refused by the loader, not met as a raster
// of petabytes.
constexpr double kMaxMapCoordinate = 100.0;  // m

// Parses map JSON text; `source` names it in error messages. A key given twice in one object is
// refused (JSON itself would silently keep the last).
Result<Map> parse_map(const std::string& json_text, const std::string& source);
// Reads and parses a file: a map_server YAML (.yaml, .yml) with its image and the side file
// `side_path` (grid_map.hpp), anything else as the course's JSON (which takes no side file).
Result<Map> load_map(const std::string& path, const std::string& side_path = "");

// Writes a map in the course's JSON format (points deduplicated, one item per line); parse_map of
// the result gives the same geometry back.
std::string to_json(const Map& map);

// The corners of a polygon in order (sides[i].a).
std::vector<Vec2> corners(const Polygon& polygon);
// Signed area (positive when the corners run counter-clockwise).
double signed_area(const Polygon& polygon);
// Derives a cabinet's data from its closed polygon (front first, sides chained, non-zero area).
Cabinet make_cabinet(int index, const Polygon& shape);

// True when p is inside the cabinet's visit square (the square in front of its front segment).
// Boundaries count as inside.
bool in_visit_square(const Cabinet& cabinet, Vec2 p);
// The visit square's corners: front.a, front.b, then the two corners at front_length outward.
std::vector<Vec2> visit_square(const Cabinet& cabinet);

// Every segment that is solid in the static map: walls and cabinet sides (doors excluded); for a
// grid map the outline of its occupied cells, cabinets included. Inline: the simulator uses map.hpp
// as a data contract without linking the loaders.
inline std::vector<Segment> static_segments(const Map& map) {
  std::vector<Segment> out = map.walls;
  if (map.grid) return out;  // the cabinets are occupied cells, already in the outline
  for (const Cabinet& c : map.cabinets) out.insert(out.end(), c.shape.sides.begin(), c.shape.sides.end());
  return out;
}
// Door outlines as segments (solid only while the door is closed).
std::vector<Segment> door_segments(const Map& map, int door_index);

// An occupancy raster of the static map. Cell (row, col) covers
// x in [origin_x + col*res, +res), y in [origin_y + row*res, +res). 1 = occupied, 0 = free.
// origin = (min_x - padding, min_y - padding); cols = floor((max_x - min_x + 2 padding) / res) + 1
// (rows likewise), so the far edge is inside. A coordinate within 1e-9 cells below a cell boundary
// counts as on it (0.3 / 0.1 is cell 3). Every cell a segment passes through is occupied
// (4-connected grid traversal).
struct Raster {
  double origin_x = 0.0;
  double origin_y = 0.0;
  double resolution = 0.05;
  int rows = 0;
  int cols = 0;
  std::vector<unsigned char> cells;  // row-major
};
// Rasterises every static segment (and, if include_doors, every door) with a margin of `padding_m`
// around the map bounds; for a grid map also every cell whose centre is in an occupied or unknown
// grid cell (unknown is not known to be free, so a planner must not go there).
Raster rasterize(const Map& map, double resolution_m, double padding_m, bool include_doors);
// Marks every cell segment s passes through (cells outside the raster are skipped).
void rasterize_segment(Raster& raster, const Segment& s);
// The cell index of a coordinate along one axis (may be outside the raster).
int cell_of(double coordinate, double origin, double resolution);

}  // namespace pp::map
