// The raster marks exactly the cells each segment passes through.
#include <catch2/catch.hpp>
#include <set>
#include <utility>

#include "map/map.hpp"

using pp::map::Raster;

namespace {

const char* kSquare = R"({
  "points": [
    {"x": 0.0, "y": 0.0}, {"x": 1.0, "y": 0.0}, {"x": 1.0, "y": 1.0}, {"x": 0.0, "y": 1.0},
    {"x": 0.05, "y": 0.05}, {"x": 0.35, "y": 0.25},
    {"x": 0.55, "y": 0.55}, {"x": 0.75, "y": 0.55}, {"x": 0.75, "y": 0.65}, {"x": 0.55, "y": 0.65}
  ],
  "walls": [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5]],
  "doors": [ [[6, 7], [7, 8], [8, 9], [9, 6]] ]
})";

using Cells = std::set<std::pair<int, int>>;  // (col, row)

Cells occupied(const Raster& r) {
  Cells out;
  for (int row = 0; row < r.rows; ++row) {
    for (int col = 0; col < r.cols; ++col) {
      if (r.cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(r.cols) + static_cast<std::size_t>(col)])
        out.insert({col, row});
    }
  }
  return out;
}

Raster blank(int n) {
  Raster r;
  r.resolution = 0.1;
  r.rows = r.cols = n;
  r.cells.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0);
  return r;
}

}  // namespace

TEST_CASE("raster of a square room with a diagonal wall, no padding", "[map][raster]") {
  const auto m = pp::map::parse_map(kSquare, "square.json");
  REQUIRE(m.ok());
  const Raster r = pp::map::rasterize(*m, 0.1, 0.0, false);
  CHECK(r.origin_x == 0.0);
  CHECK(r.origin_y == 0.0);
  CHECK(r.resolution == 0.1);
  REQUIRE(r.cols == 11);
  REQUIRE(r.rows == 11);
  Cells expected;
  for (int i = 0; i <= 10; ++i) {
    expected.insert({i, 0});
    expected.insert({i, 10});
    expected.insert({0, i});
    expected.insert({10, i});
  }
  for (auto c : Cells{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {3, 2}}) expected.insert(c);
  CHECK(occupied(r) == expected);
  CHECK(expected.size() == 44);
}

TEST_CASE("raster with padding and doors", "[map][raster]") {
  const auto m = pp::map::parse_map(kSquare, "square.json");
  REQUIRE(m.ok());
  const Raster open = pp::map::rasterize(*m, 0.1, 0.2, false);
  const Raster closed = pp::map::rasterize(*m, 0.1, 0.2, true);
  CHECK(open.origin_x == Approx(-0.2));
  CHECK(open.origin_y == Approx(-0.2));
  REQUIRE(open.cols == 15);
  REQUIRE(open.rows == 15);
  const Cells o = occupied(open), c = occupied(closed);
  CHECK(o.count({2, 2}) == 1);   // the wall corner at (0, 0)
  CHECK(o.count({1, 2}) == 0);   // padding stays free
  CHECK(o.count({12, 7}) == 1);  // the wall at x = 1
  CHECK(o.count({13, 7}) == 0);
  Cells door;
  for (int col = 7; col <= 9; ++col) {
    for (int row = 7; row <= 8; ++row) door.insert({col, row});
  }
  for (auto cell : door) {
    CHECK(o.count(cell) == 0);
    CHECK(c.count(cell) == 1);
  }
  CHECK(c.size() == o.size() + door.size());
}

TEST_CASE("a segment drawn backwards marks the same cells", "[map][raster]") {
  Raster forward = blank(5), backward = blank(5);
  pp::map::rasterize_segment(forward, {{0.05, 0.05}, {0.35, 0.25}});
  pp::map::rasterize_segment(backward, {{0.35, 0.25}, {0.05, 0.05}});
  const Cells expected{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {3, 2}};
  CHECK(occupied(forward) == expected);
  CHECK(occupied(backward) == expected);
}

TEST_CASE("a segment on a cell boundary belongs to the upper cell", "[map][raster]") {
  Raster r = blank(6);
  pp::map::rasterize_segment(r, {{0.3, 0.05}, {0.3, 0.45}});
  CHECK(occupied(r) == Cells{{3, 0}, {3, 1}, {3, 2}, {3, 3}, {3, 4}});
  CHECK(pp::map::cell_of(0.3, 0.0, 0.1) == 3);
  CHECK(pp::map::cell_of(0.29, 0.0, 0.1) == 2);
  CHECK(pp::map::cell_of(-0.05, 0.0, 0.1) == -1);
}

TEST_CASE("segments leaving the raster are clipped, not wrapped", "[map][raster]") {
  Raster r = blank(3);
  pp::map::rasterize_segment(r, {{-0.5, 0.15}, {0.9, 0.15}});
  CHECK(occupied(r) == Cells{{0, 1}, {1, 1}, {2, 1}});
}
