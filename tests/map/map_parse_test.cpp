// The loader accepts the course's format and rejects each kind of malformed file with one message
// naming the key and index.
#include <catch2/catch.hpp>
#include <string>

#include "map/map.hpp"

using pp::map::parse_map;

namespace {

// A 4 x 3 room, one cabinet against the east wall (front facing -x, its pairs written in mixed
// directions), one door polygon and a start area.
const char* kGood = R"({
  "points": [
    {"x": 0.0, "y": 0.0, "_comment": 0}, {"x": 4.0, "y": 0.0}, {"x": 4.0, "y": 3.0}, {"x": 0.0, "y": 3.0},
    {"x": 3.6, "y": 1.0}, {"x": 4.0, "y": 1.0}, {"x": 4.0, "y": 1.4}, {"x": 3.6, "y": 1.4},
    {"x": 1.0, "y": 2.9}, {"x": 1.8, "y": 2.9}, {"x": 1.8, "y": 3.0}, {"x": 1.0, "y": 3.0},
    {"x": 0.5, "y": 0.5}, {"x": 1.5, "y": 0.5}, {"x": 1.5, "y": 1.5}, {"x": 0.5, "y": 1.5}
  ],
  "walls": [[0, 1], [1, 2], [2, 3], [3, 0]],
  "cabinets": [ [[7, 4], [5, 4], [5, 6], [6, 7]] ],
  "doors": [ [[8, 9], [9, 10], [10, 11], [11, 8]] ],
  "start_area": [[12, 13], [13, 14], [14, 15], [15, 12]]
})";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  const auto r = parse_map(text, "bad.json");
  REQUIRE_FALSE(r.ok());
  return r.error();
}

}  // namespace

TEST_CASE("a good map loads with every part", "[map]") {
  const auto r = parse_map(kGood, "good.json");
  REQUIRE(r.ok());
  const auto& m = *r;
  CHECK(m.source == "good.json");
  CHECK(m.points.size() == 16);
  REQUIRE(m.walls.size() == 4);
  CHECK(m.walls[1].a.x == 4.0);
  CHECK(m.walls[1].b.y == 3.0);
  REQUIRE(m.cabinets.size() == 1);
  REQUIRE(m.doors.size() == 1);
  REQUIRE(m.start_area.has_value());
  CHECK(m.start_area->sides.size() == 4);
  CHECK(m.bounds.min_x == 0.0);
  CHECK(m.bounds.min_y == 0.0);
  CHECK(m.bounds.max_x == 4.0);
  CHECK(m.bounds.max_y == 3.0);
}

TEST_CASE("polygon sides are oriented into a chain, front kept first", "[map]") {
  const auto r = parse_map(kGood, "good.json");
  REQUIRE(r.ok());
  const auto& sides = r->cabinets[0].shape.sides;
  REQUIRE(sides.size() == 4);
  // File: [7,4] [5,4] [5,6] [6,7] -> 7->4, 4->5, 5->6, 6->7.
  CHECK(sides[0].a.x == 3.6);
  CHECK(sides[0].a.y == 1.4);
  CHECK(sides[0].b.y == 1.0);
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const auto& next = sides[(i + 1) % sides.size()];
    CHECK(sides[i].b.x == next.a.x);
    CHECK(sides[i].b.y == next.a.y);
  }
}

TEST_CASE("optional keys may be absent", "[map]") {
  const auto r = parse_map(R"({"points": [{"x": 0, "y": 0}, {"x": 1, "y": 0}], "walls": [[0, 1]]})", "m.json");
  REQUIRE(r.ok());
  CHECK(r->walls.size() == 1);
  CHECK(r->cabinets.empty());
  CHECK(r->doors.empty());
  CHECK_FALSE(r->start_area.has_value());
}

TEST_CASE("malformed maps are rejected naming key and index", "[map]") {
  const std::string good = kGood;
  SECTION("not JSON") { CHECK(error_of("{\"points\": [").rfind("bad.json: not valid JSON", 0) == 0); }
  SECTION("not an object") { CHECK(error_of("[1, 2]") == "bad.json: a map must be a JSON object, not array"); }
  SECTION("missing points") {
    CHECK(error_of(R"({"walls": []})") == "bad.json: key 'points': missing (a map needs points and walls)");
  }
  SECTION("missing walls") {
    CHECK(error_of(R"({"points": [{"x": 0, "y": 0}]})") ==
          "bad.json: key 'walls': missing (a map needs points and walls)");
  }
  SECTION("unknown top-level key") {
    CHECK(error_of(replace(good, "\"walls\"", "\"wall\"")) ==
          "bad.json: key 'wall': unknown key (a map has points, walls, cabinets, doors, start_area)");
  }
  SECTION("unknown key in a point") {
    CHECK(error_of(replace(good, "{\"x\": 4.0, \"y\": 0.0}", "{\"x\": 4.0, \"y\": 0.0, \"z\": 1}")) ==
          "bad.json: key 'points[1].z': unknown key (a point has x, y and an optional _comment)");
  }
  SECTION("missing coordinate") {
    CHECK(error_of(replace(good, "{\"x\": 4.0, \"y\": 0.0}", "{\"x\": 4.0}")) ==
          "bad.json: key 'points[1].y': missing");
  }
  SECTION("non-number coordinate") {
    CHECK(error_of(replace(good, "{\"x\": 4.0, \"y\": 3.0}", "{\"x\": \"4\", \"y\": 3.0}")) ==
          "bad.json: key 'points[2].x': must be a number, not string");
  }
  SECTION("NaN is not JSON") {
    CHECK(error_of(replace(good, "{\"x\": 4.0, \"y\": 3.0}", "{\"x\": NaN, \"y\": 3.0}"))
              .rfind("bad.json: not valid JSON", 0) == 0);
  }
  SECTION("overflowing number") {
    const std::string e = error_of(replace(good, "{\"x\": 4.0, \"y\": 3.0}", "{\"x\": 1e999, \"y\": 3.0}"));
    CHECK((e == "bad.json: key 'points[2].x': must be finite, not inf" || e.rfind("bad.json: not valid JSON", 0) == 0));
  }
  SECTION("wall index out of range") {
    CHECK(error_of(replace(good, "[[0, 1], [1, 2], [2, 3], [3, 0]]", "[[0, 1], [1, 2], [2, 16], [3, 0]]")) ==
          "bad.json: key 'walls[2][1]': point 16 does not exist (points has 0..15)");
  }
  SECTION("negative index") {
    CHECK(error_of(replace(good, "[[0, 1], [1, 2]", "[[-1, 1], [1, 2]")) ==
          "bad.json: key 'walls[0][0]': point -1 does not exist (points has 0..15)");
  }
  SECTION("huge index") {
    CHECK(error_of(replace(good, "[[0, 1], [1, 2]", "[[0, 18446744073709551615], [1, 2]")) ==
          "bad.json: key 'walls[0][1]': point 18446744073709551615 does not exist (points has 0..15)");
  }
  SECTION("fractional index") {
    CHECK(error_of(replace(good, "[[0, 1], [1, 2]", "[[0, 1.5], [1, 2]")) ==
          "bad.json: key 'walls[0][1]': must be an integer point index, not the number 1.5");
  }
  SECTION("wall is not a pair") {
    CHECK(error_of(replace(good, "[[0, 1], [1, 2]", "[[0, 1, 2], [1, 2]")) ==
          "bad.json: key 'walls[0]': must be a pair [a, b] of point indices, not an array of 3");
  }
  SECTION("zero-length wall") {
    CHECK(error_of(replace(good, "[[0, 1], [1, 2]", "[[0, 1], [2, 2]")) ==
          "bad.json: key 'walls[1]': zero-length segment (points 2 and 2 are both at (4, 3))");
  }
  SECTION("zero-length wall between two equal points") {
    CHECK(error_of(replace(replace(good, "{\"x\": 0.5, \"y\": 0.5}", "{\"x\": 4.0, \"y\": 3.0}"), "[[0, 1], [1, 2]",
                           "[[0, 1], [2, 12]")) ==
          "bad.json: key 'walls[1]': zero-length segment (points 2 and 12 are both at (4, 3))");
  }
  SECTION("cabinet not closed") {
    CHECK(error_of(replace(good, "[[7, 4], [5, 4], [5, 6], [6, 7]]", "[[7, 4], [5, 4], [5, 6], [6, 2]]")) ==
          "bad.json: key 'cabinets[0]': polygon not closed: the last segment ends at point 2 (4, 3), "
          "the first starts at point 7 (3.6, 1.4)");
  }
  SECTION("cabinet sides do not chain") {
    CHECK(error_of(replace(good, "[[7, 4], [5, 4], [5, 6], [6, 7]]", "[[7, 4], [5, 4], [2, 6], [6, 7]]")) ==
          "bad.json: key 'cabinets[0][2]': does not start where cabinets[0][1] ends (point 5 at (4, 1)): "
          "a polygon's segments must chain");
  }
  SECTION("first two cabinet sides do not touch") {
    CHECK(error_of(replace(good, "[[7, 4], [5, 4], [5, 6], [6, 7]]", "[[7, 4], [5, 6], [6, 7], [4, 5]]")) ==
          "bad.json: key 'cabinets[0][1]': does not touch cabinets[0][0]: a polygon's segments must chain, "
          "each starting where the previous one ends");
  }
  SECTION("polygon too short") {
    CHECK(error_of(replace(good, "[[7, 4], [5, 4], [5, 6], [6, 7]]", "[[7, 4], [4, 7]]")) ==
          "bad.json: key 'cabinets[0]': a closed polygon needs at least 3 segments, has 2");
  }
  SECTION("flat polygon") {
    CHECK(error_of(replace(good, "[[7, 4], [5, 4], [5, 6], [6, 7]]", "[[1, 5], [5, 6], [6, 1]]")) ==
          "bad.json: key 'cabinets[0]': polygon has zero area");
  }
  SECTION("door not closed") {
    CHECK(error_of(replace(good, "[[8, 9], [9, 10], [10, 11], [11, 8]]", "[[8, 9], [9, 10], [10, 11], [11, 3]]")) ==
          "bad.json: key 'doors[0]': polygon not closed: the last segment ends at point 3 (0, 3), "
          "the first starts at point 8 (1, 2.9)");
  }
  SECTION("start area index out of range") {
    CHECK(error_of(
              replace(good, "[[12, 13], [13, 14], [14, 15], [15, 12]]", "[[12, 13], [13, 14], [14, 99], [15, 12]]")) ==
          "bad.json: key 'start_area[2][1]': point 99 does not exist (points has 0..15)");
  }
  SECTION("cabinets of the wrong type") {
    CHECK(error_of(replace(good, "\"cabinets\": [ [[7, 4], [5, 4], [5, 6], [6, 7]] ]", "\"cabinets\": {}")) ==
          "bad.json: key 'cabinets': must be an array of polygons, not object");
  }
  SECTION("empty points") { CHECK(error_of(R"({"points": [], "walls": []})") == "bad.json: key 'points': is empty"); }
}

TEST_CASE("load_map names the file it could not open", "[map]") {
  const auto r = pp::map::load_map("/nonexistent/x.json");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() == "/nonexistent/x.json: cannot open the map file");
}

TEST_CASE("to_json writes a map that parses back to the same geometry", "[map]") {
  const auto a = parse_map(kGood, "good.json");
  REQUIRE(a.ok());
  const auto b = parse_map(pp::map::to_json(*a), "written.json");
  REQUIRE(b.ok());
  REQUIRE(b->walls.size() == a->walls.size());
  for (std::size_t i = 0; i < a->walls.size(); ++i) {
    CHECK(b->walls[i].a.x == a->walls[i].a.x);
    CHECK(b->walls[i].a.y == a->walls[i].a.y);
    CHECK(b->walls[i].b.x == a->walls[i].b.x);
    CHECK(b->walls[i].b.y == a->walls[i].b.y);
  }
  REQUIRE(b->cabinets.size() == 1);
  CHECK(b->cabinets[0].target.x == a->cabinets[0].target.x);
  CHECK(b->cabinets[0].target.theta == a->cabinets[0].target.theta);
  CHECK(b->doors.size() == 1);
  REQUIRE(b->start_area.has_value());
  // Every point is used once and written once.
  CHECK(b->points.size() == 16);
  // Written once more, the text is identical.
  CHECK(pp::map::to_json(*b) == pp::map::to_json(*a));
}
