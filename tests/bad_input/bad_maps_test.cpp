// Bad maps: every kind the issue's sweep found (a stray far point, a duplicate key, files that are
// not files) and the kinds already refused, each written to a file and given to load_map, which must
// refuse it with the file and the key in the message.
#include <catch2/catch.hpp>

#include "bad_files.hpp"
#include "map/map.hpp"

using bad_input::Case;
using bad_input::edit;
using bad_input::write_file;

namespace {

// A 4 m room with a cabinet, a door and a start area; each point on its own line.
const std::string kGood = R"({
  "points": [
    {"x": 0.0, "y": 0.0, "_comment": 0},
    {"x": 4.0, "y": 0.0, "_comment": 1},
    {"x": 4.0, "y": 4.0, "_comment": 2},
    {"x": 0.0, "y": 4.0, "_comment": 3},
    {"x": 0.2, "y": 0.2, "_comment": 4},
    {"x": 0.6, "y": 0.2, "_comment": 5},
    {"x": 0.6, "y": 0.6, "_comment": 6},
    {"x": 0.2, "y": 0.6, "_comment": 7},
    {"x": 2.0, "y": 3.8, "_comment": 8},
    {"x": 2.2, "y": 3.8, "_comment": 9},
    {"x": 2.2, "y": 3.9, "_comment": 10},
    {"x": 2.0, "y": 3.9, "_comment": 11},
    {"x": 1.5, "y": 1.5, "_comment": 12},
    {"x": 2.5, "y": 1.5, "_comment": 13},
    {"x": 2.5, "y": 2.5, "_comment": 14},
    {"x": 1.5, "y": 2.5, "_comment": 15}
  ],
  "walls": [[0, 1], [1, 2], [2, 3], [3, 0]],
  "cabinets": [[[4, 5], [5, 6], [6, 7], [7, 4]]],
  "doors": [[[8, 9], [9, 10], [10, 11], [11, 8]]],
  "start_area": [[12, 13], [13, 14], [14, 15], [15, 12]]
}
)";

const std::string kPoint4 = R"({"x": 0.2, "y": 0.2, "_comment": 4})";
const std::string kWalls = R"("walls": [[0, 1], [1, 2], [2, 3], [3, 0]])";
const std::string kCabinets = R"("cabinets": [[[4, 5], [5, 6], [6, 7], [7, 4]]])";
const std::string kDoors = R"("doors": [[[8, 9], [9, 10], [10, 11], [11, 8]]])";
const std::string kStart = R"("start_area": [[12, 13], [13, 14], [14, 15], [15, 12]])";

Case point4(const std::string& name, const std::string& point, std::vector<std::string> expect) {
  return {name, edit(kGood, kPoint4, point), std::move(expect)};
}

// Long on purpose: one table of every bad map, each case a line or two with the error it must give.
// NOLINTNEXTLINE(readability-function-size)
std::vector<Case> bad_maps() {
  return {
      // The issue's crashes: one stray point far away; the extent is |x|, |y| <= 100 m.
      point4("stray point at 1e6 m", R"({"x": 1e6, "y": 0.2})",
             {"'points[4].x'", "1e+06 is outside the map extent (|x| <= 100 m)"}),
      point4("stray point at 1e300 m", R"({"x": 0.2, "y": 1e300})",
             {"'points[4].y'", "1e+300 is outside the map extent (|y| <= 100 m)"}),
      point4("stray point at -1e6 m", R"({"x": -1e6, "y": 0.2})", {"'points[4].x'", "-1e+06", "map extent"}),
      point4("point just past the extent", R"({"x": 100.001, "y": 0.2})", {"'points[4].x'", "100.001", "map extent"}),
      point4("point at -100.5 m in y", R"({"x": 0.2, "y": -100.5})", {"'points[4].y'", "-100.5", "map extent"}),
      point4("point at 1.7e308 m", R"({"x": 1.7e308, "y": 0.2})", {"'points[4].x'", "map extent"}),
      point4("point past double range", R"({"x": 1e400, "y": 0.2})",
             {"not valid JSON", "number overflow parsing '1e400'"}),
      // Duplicate keys: JSON would keep the last silently.
      point4("duplicate x in a point", R"({"x": 0.2, "x": 0.3, "y": 0.2})", {"'points[4].x'", "given twice"}),
      point4("duplicate y in a point", R"({"x": 0.2, "y": 0.2, "y": 9})", {"'points[4].y'", "given twice"}),
      point4("duplicate _comment", R"({"x": 0.2, "y": 0.2, "_comment": 1, "_comment": 2})",
             {"'points[4]._comment'", "given twice"}),
      {"duplicate walls", edit(kGood, kWalls, kWalls + ",\n  " + kWalls), {"'walls'", "given twice"}},
      {"duplicate points", edit(kGood, R"("walls":)", R"("points": [], "walls":)"), {"'points'", "given twice"}},
      {"duplicate start_area", edit(kGood, kStart, kStart + ",\n  " + kStart), {"'start_area'", "given twice"}},
      {"duplicate doors", edit(kGood, kDoors, kDoors + ",\n  " + kDoors), {"'doors'", "given twice"}},
      // Points.
      point4("point is a number", "7", {"'points[4]'", "must be an object"}),
      point4("point is a list", "[0.2, 0.2]", {"'points[4]'", "must be an object"}),
      point4("point without x", R"({"y": 0.2})", {"'points[4].x'", "missing"}),
      point4("point without y", R"({"x": 0.2})", {"'points[4].y'", "missing"}),
      point4("x is text", R"({"x": "0.2", "y": 0.2})", {"'points[4].x'", "must be a number"}),
      point4("x is null", R"({"x": null, "y": 0.2})", {"'points[4].x'", "must be a number"}),
      point4("y is true", R"({"x": 0.2, "y": true})", {"'points[4].y'", "must be a number"}),
      point4("unknown key in a point", R"({"x": 0.2, "y": 0.2, "z": 0})", {"'points[4].z'", "unknown key"}),
      point4("NaN is not JSON", R"({"x": NaN, "y": 0.2})", {"not valid JSON"}),
      point4("Infinity is not JSON", R"({"x": Infinity, "y": 0.2})", {"not valid JSON"}),
      {"points missing", edit(kGood, R"("points": [)", R"("pts": [)"), {"'pts'", "unknown key"}},
      {"points is an object",
       edit(edit(kGood, R"("points": [)", R"("points": {"a": [)"), "\n  ],\n  \"walls\"", "\n  ]},\n  \"walls\""),
       {"'points'", "must be an array"}},
      {"points empty", R"({"points": [], "walls": []})", {"'points'", "is empty"}},
      {"no points key", R"({"walls": []})", {"'points'", "missing"}},
      // Walls.
      {"walls missing", edit(kGood, kWalls + ",", ""), {"'walls'", "missing"}},
      {"walls is a number", edit(kGood, kWalls, R"("walls": 4)"), {"'walls'", "must be an array"}},
      {"wall of three indices", edit(kGood, "[[0, 1], [1, 2]", "[[0, 1, 2], [1, 2]"), {"'walls[0]'", "pair"}},
      {"wall of one index", edit(kGood, "[[0, 1], [1, 2]", "[[0], [1, 2]"), {"'walls[0]'", "pair"}},
      {"wall is an object", edit(kGood, "[[0, 1], [1, 2]", R"([{"a": 0}, [1, 2])"), {"'walls[0]'", "pair"}},
      {"wall index out of range",
       edit(kGood, "[[0, 1], [1, 2]", "[[0, 16], [1, 2]"),
       {"'walls[0][1]'", "does not exist (points has 0..15)"}},
      {"wall index negative", edit(kGood, "[[0, 1], [1, 2]", "[[-1, 1], [1, 2]"), {"'walls[0][0]'", "does not exist"}},
      {"wall index 2^64-1",
       edit(kGood, "[[0, 1], [1, 2]", "[[18446744073709551615, 1], [1, 2]"),
       {"'walls[0][0]'", "does not exist"}},
      {"wall index 1e30", edit(kGood, "[[0, 1], [1, 2]", "[[1e30, 1], [1, 2]"), {"'walls[0][0]'", "integer"}},
      {"wall index fractional", edit(kGood, "[[0, 1], [1, 2]", "[[0.5, 1], [1, 2]"), {"'walls[0][0]'", "integer"}},
      {"wall index text", edit(kGood, "[[0, 1], [1, 2]", R"([["0", 1], [1, 2])"), {"'walls[0][0]'", "integer"}},
      {"zero-length wall", edit(kGood, "[[0, 1], [1, 2]", "[[1, 1], [1, 2]"), {"'walls[0]'", "zero-length"}},
      // Cabinets, doors, start area.
      {"cabinets is an object", edit(kGood, kCabinets, R"("cabinets": {})"), {"'cabinets'", "must be an array"}},
      {"cabinet of two segments",
       edit(kGood, kCabinets, R"("cabinets": [[[4, 5], [5, 4]]])"),
       {"'cabinets[0]'", "at least 3"}},
      {"cabinet not closed",
       edit(kGood, kCabinets, R"("cabinets": [[[4, 5], [5, 6], [6, 7]]])"),
       {"'cabinets[0]'", "not closed"}},
      {"cabinet not chained",
       edit(kGood, kCabinets, R"("cabinets": [[[4, 5], [6, 7], [7, 4]]])"),
       {"'cabinets[0][1]'", "chain"}},
      {"cabinet zero area", edit(kGood, kCabinets, R"("cabinets": [[[0, 1], [1, 0], [0, 1]]])"), {"'cabinets[0]'"}},
      {"cabinet index out of range",
       edit(kGood, kCabinets, R"("cabinets": [[[4, 5], [5, 6], [6, 99]]])"),
       {"'cabinets[0][2][1]'", "does not exist"}},
      {"doors is text", edit(kGood, kDoors, R"("doors": "none")"), {"'doors'", "must be an array"}},
      {"door not closed",
       edit(kGood, kDoors, R"("doors": [[[8, 9], [9, 10], [10, 11]]])"),
       {"'doors[0]'", "not closed"}},
      {"start_area not closed",
       edit(kGood, kStart, R"("start_area": [[12, 13], [13, 14], [14, 15]])"),
       {"'start_area'", "not closed"}},
      {"start_area of one segment", edit(kGood, kStart, R"("start_area": [[12, 13]])"), {"'start_area'", "at least 3"}},
      // The whole file.
      {"unknown top-level key", edit(kGood, kStart, kStart + R"(, "exits": [])"), {"'exits'", "unknown key"}},
      {"a list, not an object", "[1, 2, 3]", {"a map must be a JSON object"}},
      {"empty file", "", {"not valid JSON"}},
      {"truncated", kGood.substr(0, kGood.size() / 2), {"not valid JSON"}},
      {"trailing garbage", kGood + "}", {"not valid JSON"}},
      {"deeply nested", std::string(100000, '[') + std::string(100000, ']'), {"a map must be a JSON object"}},
  };
}

std::string load_error(const std::string& path) {
  const auto m = pp::map::load_map(path);
  REQUIRE_FALSE(m.ok());
  return m.error();
}

}  // namespace

TEST_CASE("bad maps: the good one loads, each bad one is refused naming the file and the key", "[bad_input]") {
  {
    const std::string path = write_file("good.json", kGood);
    const auto m = pp::map::load_map(path);
    INFO((m.ok() ? "" : m.error()));
    REQUIRE(m.ok());
    CHECK(m->cabinets.size() == 1);
    // The extent itself is allowed.
    CHECK(pp::map::load_map(write_file("edge.json", edit(kGood, kPoint4, R"({"x": -100, "y": 100})"))).ok());
  }
  bad_input::check_cases(bad_maps(), "bad_map", ".json", ": ", load_error);
}

TEST_CASE("bad maps: only regular files below 16 MiB are read", "[bad_input]") {
  bad_input::check_file_kinds("map", ".json", load_error);
  SECTION("no such file") {
    CHECK(load_error("/nonexistent/x.json") == "/nonexistent/x.json: cannot open the map file");
  }
}
