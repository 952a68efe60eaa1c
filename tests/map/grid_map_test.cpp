// Grid maps (issue 17): map_server's reading of the pixels (trinary, scale, raw, negate, origin
// and yaw), the outline every module sees, the planning raster's unknown cells, and the shipped
// hospital converted to a grid, which must keep every face and every cabinet where the JSON has it.
#include "map/grid_map.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "map/map.hpp"

using namespace pp;
using map::CellState;

namespace {

const std::string kMaps = std::string(PICOPILOT_SOURCE_DIR) + "/maps/";

std::string temp_path(const std::string& name) {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("picopilot_grid_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir + "/" + name;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

// A binary PGM with the given grey values, top line first.
std::string pgm(const std::vector<std::vector<int>>& lines) {
  std::string out = "P5\n" + std::to_string(lines[0].size()) + " " + std::to_string(lines.size()) + "\n255\n";
  for (const auto& l : lines)
    for (int v : l) out += static_cast<char>(v);
  return out;
}

map::Map load_grid(const std::string& image_text, const std::string& yaml_rest) {
  write(temp_path("g.pgm"), image_text);
  write(temp_path("g.yaml"), "image: g.pgm\n" + yaml_rest);
  auto m = map::load_map(temp_path("g.yaml"));
  INFO(m.error());
  REQUIRE(m.ok());
  return *m;
}

const std::string kPlain =
    "resolution: 0.1\norigin: [1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

double nearest(const std::vector<Segment>& segments, Vec2 p) {
  double best = INFINITY;
  for (const Segment& s : segments) best = std::min(best, distance(p, s));
  return best;
}

}  // namespace

TEST_CASE("trinary: dark is occupied, light free, grey unknown; the image's first line is the map's top",
          "[map][grid]") {
  // Top line: occupied, unknown; bottom line: free, occupied.
  const map::Map m = load_grid(pgm({{0, 205}, {254, 10}}), kPlain);
  REQUIRE(m.grid);
  const map::OccupancyGrid& g = *m.grid;
  CHECK(g.rows == 2);
  CHECK(g.cols == 2);
  CHECK(g.at(1, 0) == CellState::occupied);
  CHECK(g.at(1, 1) == CellState::unknown);
  CHECK(g.at(0, 0) == CellState::free);
  CHECK(g.at(0, 1) == CellState::occupied);
  // The origin is the image's lower-left corner.
  CHECK(g.state_at({1.05, 2.05}) == CellState::free);
  CHECK(g.state_at({1.15, 2.15}) == CellState::unknown);
  CHECK(g.state_at({0.95, 2.05}) == CellState::unknown);  // off the image
  CHECK(m.bounds.min_x == Approx(1.0));
  CHECK(m.bounds.max_y == Approx(2.2));
}

TEST_CASE("negate swaps dark and light; raw reads the occupancy itself; scale's middle is unknown", "[map][grid]") {
  const std::string image = pgm({{0, 100, 254}});
  const map::Map neg =
      load_grid(image, "resolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  CHECK(neg.grid->at(0, 0) == CellState::free);
  CHECK(neg.grid->at(0, 2) == CellState::occupied);
  const map::Map raw =
      load_grid(image, "resolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: raw\n");
  CHECK(raw.grid->at(0, 0) == CellState::free);      // occupancy 0
  CHECK(raw.grid->at(0, 1) == CellState::occupied);  // occupancy 100
  CHECK(raw.grid->at(0, 2) == CellState::unknown);   // 254 is no occupancy
  const map::Map scale =
      load_grid(image, "resolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n");
  CHECK(scale.grid->at(0, 0) == CellState::occupied);
  CHECK(scale.grid->at(0, 1) == CellState::unknown);  // p = 0.61: between the thresholds
  CHECK(scale.grid->at(0, 2) == CellState::free);
}

TEST_CASE("the outline of the occupied cells: one segment per straight run, turned with the origin's yaw",
          "[map][grid]") {
  // One 3-cell bar: 4 segments, the long sides merged.
  const map::Map bar = load_grid(pgm({{254, 254, 254, 254, 254}, {254, 0, 0, 0, 254}, {254, 254, 254, 254, 254}}),
                                 "resolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  REQUIRE(bar.walls.size() == 4);
  double total = 0.0;
  for (const Segment& s : bar.walls) total += length(s);
  CHECK(total == Approx(2 * 1.5 + 2 * 0.5));
  CHECK(nearest(bar.walls, {0.5, 0.75}) == Approx(0.0).margin(1e-12));  // the bar's left end
  CHECK(nearest(bar.walls, {1.25, 1.0}) == Approx(0.0).margin(1e-12));  // its top side
  CHECK(nearest(bar.walls, {1.25, 0.75}) == Approx(0.25));              // inside, 0.25 from both long sides
  // A quarter turn about the origin: the bar stands upright at x in [-1, -0.5].
  const map::Map turned =
      load_grid(pgm({{254, 254, 254, 254, 254}, {254, 0, 0, 0, 254}, {254, 254, 254, 254, 254}}),
                "resolution: 0.5\norigin: [0, 0, 1.5707963267948966]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  CHECK(turned.grid->state_at({-0.75, 1.25}) == CellState::occupied);
  CHECK(turned.grid->state_at({0.75, 1.25}) == CellState::unknown);
  CHECK(nearest(turned.walls, {-0.5, 1.25}) == Approx(0.0).margin(1e-12));
  // A checkerboard corner: two occupied cells touching diagonally give 8 sides, not a merged run.
  const map::Map diag = load_grid(pgm({{0, 254}, {254, 0}}),
                                  "resolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  CHECK(diag.walls.size() == 8);
}

TEST_CASE("the planning raster of a grid map marks unknown cells, not only the outline", "[map][grid]") {
  // Free on the left, unknown on the right: nothing occupied, so no outline.
  const map::Map m = load_grid(pgm({{254, 254, 205, 205}, {254, 254, 205, 205}}),
                               "resolution: 0.5\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  CHECK(m.walls.empty());
  const map::Raster r = map::rasterize(m, 0.25, 0.0, false);
  const auto cell = [&](double x, double y) {
    return r.cells[static_cast<std::size_t>(map::cell_of(y, r.origin_y, 0.25)) * r.cols +
                   static_cast<std::size_t>(map::cell_of(x, r.origin_x, 0.25))];
  };
  CHECK(cell(0.3, 0.3) == 0);
  CHECK(cell(1.7, 0.3) == 1);
  CHECK(cell(1.1, 0.9) == 1);
}

TEST_CASE("the hospital converted to a 0.025 m grid keeps its faces, cabinets, doors and start area", "[map][grid]") {
  auto json = map::load_map(kMaps + "hospital.json");
  REQUIRE(json.ok());
  auto grid = map::load_map(kMaps + "hospital_grid.yaml", kMaps + "hospital_grid.side.yaml");
  INFO(grid.error());
  REQUIRE(grid.ok());
  REQUIRE(grid->grid);
  CHECK(grid->grid->resolution == 0.025);

  // The shipped files are what convert writes today.
  const map::OccupancyGrid fresh = map::grid_of(*json, 0.025);
  CHECK(fresh.rows == grid->grid->rows);
  CHECK(fresh.cols == grid->grid->cols);
  CHECK(fresh.cells == grid->grid->cells);

  REQUIRE(grid->cabinets.size() == json->cabinets.size());
  for (std::size_t i = 0; i < json->cabinets.size(); ++i) {
    INFO("cabinet " << i);
    CHECK(grid->cabinets[i].target.x == Approx(json->cabinets[i].target.x).margin(1e-12));
    CHECK(grid->cabinets[i].target.y == Approx(json->cabinets[i].target.y).margin(1e-12));
    CHECK(grid->cabinets[i].target.theta == Approx(json->cabinets[i].target.theta).margin(1e-12));
    CHECK(grid->grid->state_at(json->cabinets[i].centre) == CellState::occupied);
  }
  REQUIRE(grid->doors.size() == json->doors.size());
  REQUIRE(grid->start_area);
  CHECK(map::signed_area(*grid->start_area) == Approx(map::signed_area(*json->start_area)));

  // Every face the robot can see (free on one side) is on the outline, to rounding.
  const std::vector<Segment> outline = grid->walls;
  const std::vector<Segment> faces = map::static_segments(*json);
  int checked = 0;
  for (const Segment& s : faces) {
    const double len = length(s);
    const Vec2 u = (1.0 / len) * (s.b - s.a), n{-u.y, u.x};
    for (double t = 0.0125; t < len; t += 0.05) {
      const Vec2 p = s.a + t * u;
      const bool seen = grid->grid->state_at(p + 0.0125 * n) == CellState::free ||
                        grid->grid->state_at(p - 0.0125 * n) == CellState::free;
      if (!seen) continue;
      ++checked;
      INFO("face (" << s.a.x << ", " << s.a.y << ")-(" << s.b.x << ", " << s.b.y << ") at t " << t);
      CHECK(nearest(outline, p) < 1e-9);
    }
  }
  CHECK(checked > 500);
  // And the outline invents nothing: each of its pieces lies on a JSON face.
  for (const Segment& s : outline) {
    INFO("outline (" << s.a.x << ", " << s.a.y << ")-(" << s.b.x << ", " << s.b.y << ")");
    CHECK(nearest(faces, 0.5 * (s.a + s.b)) < 1e-9);
  }
  // Outside the building is unknown, the start area free.
  CHECK(grid->grid->state_at({-0.2, 0.0}) == CellState::unknown);
  CHECK(grid->grid->state_at({3.25, -2.5}) == CellState::free);
}

TEST_CASE("convert draws a wall given as a single line one cell thick", "[map][grid]") {
  // A 2 m room with a thin partition from the south wall to the middle.
  auto m = map::parse_map(R"({"points": [{"x": 0, "y": 0}, {"x": 2, "y": 0}, {"x": 2, "y": 2}, {"x": 0, "y": 2},
                                          {"x": 1.01, "y": 0}, {"x": 1.01, "y": 1}],
                               "walls": [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5]]})",
                          "thin");
  REQUIRE(m.ok());
  const map::OccupancyGrid g = map::grid_of(*m, 0.1);
  CHECK(g.state_at({1.01, 0.5}) == CellState::occupied);
  CHECK(g.state_at({0.9, 0.5}) == CellState::free);
  CHECK(g.state_at({1.15, 0.5}) == CellState::free);
  CHECK(g.state_at({1.01, 1.5}) == CellState::free);
  // The room's own walls, single lines too, are drawn.
  CHECK(g.state_at({0.5, 0.0}) == CellState::occupied);
  CHECK(g.state_at({2.0, 1.5}) == CellState::occupied);
}
