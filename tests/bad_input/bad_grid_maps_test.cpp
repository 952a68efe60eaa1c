// Bad grid maps (issue 17): map_server YAML files and side files that must be refused, each naming
// the file, the key and the value: a missing image, a resolution <= 0, thresholds out of order, an
// image that is all unknown, a start area off the map, a cabinet the image does not show.
#include <catch2/catch.hpp>

#include "bad_files.hpp"
#include "map/grid_map.hpp"

using bad_input::Case;
using bad_input::edit;
using bad_input::write_file;

namespace {

// A binary PGM from text lines, top line first: '#' occupied (0), '.' free (254), '?' unknown (205).
std::string pgm(const std::vector<std::string>& lines) {
  std::string out = "P5\n" + std::to_string(lines[0].size()) + " " + std::to_string(lines.size()) + "\n255\n";
  for (const std::string& l : lines)
    for (char c : l) out += static_cast<char>(c == '#' ? 0 : (c == '.' ? 254 : 205));
  return out;
}

// 4 x 3 m at 0.5 m: a walled room with one cabinet block (x 1..2, y 1..1.5).
const std::vector<std::string> kRoom = {
    "########", "#......#", "#......#", "#.##...#", "#......#", "########",
};

const std::string kGoodYaml = R"(image: room.pgm
resolution: 0.5
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
)";

const std::string kGoodSide = R"(cabinets:
  - {corners: [[1.0, 1.0], [2.0, 1.0], [2.0, 1.5], [1.0, 1.5]]}
doors:
  - {corners: [[2.5, 0.5], [3.0, 0.5], [3.0, 0.6], [2.5, 0.6]]}
start_area: [[2.5, 1.75], [3.5, 1.75], [3.5, 2.25], [2.5, 2.25]]
)";

std::vector<Case> bad_grid_yaml() {
  return {
      {"no image key", edit(kGoodYaml, "image: room.pgm\n", ""), {"key 'image'", "missing"}},
      {"image file missing",
       edit(kGoodYaml, "room.pgm", "nowhere.pgm"),
       {"key 'image'", "nowhere.pgm", "does not exist"}},
      {"image is not an image", edit(kGoodYaml, "room.pgm", "not_an_image.pgm"), {"key 'image'", "not an image"}},
      {"image empty", edit(kGoodYaml, "room.pgm", "''"), {"key 'image'", "is empty"}},
      {"resolution 0",
       edit(kGoodYaml, "resolution: 0.5", "resolution: 0"),
       {"key 'resolution'", "must be > 0", "not 0"}},
      {"resolution negative", edit(kGoodYaml, "resolution: 0.5", "resolution: -0.05"), {"key 'resolution'", "-0.05"}},
      {"resolution text",
       edit(kGoodYaml, "resolution: 0.5", "resolution: fine"),
       {"key 'resolution'", "must be a number", "fine"}},
      {"resolution missing", edit(kGoodYaml, "resolution: 0.5\n", ""), {"key 'resolution'", "missing"}},
      {"thresholds swapped",
       edit(edit(kGoodYaml, "occupied_thresh: 0.65", "occupied_thresh: 0.2"), "free_thresh: 0.196", "free_thresh: 0.7"),
       {"key 'free_thresh'", "out of order", "free_thresh 0.7", "occupied_thresh 0.2"}},
      {"thresholds equal",
       edit(kGoodYaml, "free_thresh: 0.196", "free_thresh: 0.65"),
       {"out of order", "free_thresh 0.65"}},
      {"occupied_thresh above 1",
       edit(kGoodYaml, "occupied_thresh: 0.65", "occupied_thresh: 1.5"),
       {"out of order", "occupied_thresh 1.5"}},
      {"free_thresh negative",
       edit(kGoodYaml, "free_thresh: 0.196", "free_thresh: -0.1"),
       {"out of order", "free_thresh -0.1"}},
      {"origin of two numbers", edit(kGoodYaml, "[0.0, 0.0, 0.0]", "[0.0, 0.0]"), {"key 'origin'", "[x, y, yaw]"}},
      {"origin far away",
       edit(kGoodYaml, "[0.0, 0.0, 0.0]", "[1e6, 0.0, 0.0]"),
       {"key 'origin[0]'", "1e+06", "map extent"}},
      {"origin yaw NaN",
       edit(kGoodYaml, "[0.0, 0.0, 0.0]", "[0.0, 0.0, .nan]"),
       {"key 'origin[2]'", "must be a number, not '.nan'"}},
      {"image beyond the extent",
       edit(kGoodYaml, "[0.0, 0.0, 0.0]", "[99.0, 0.0, 0.0]"),
       {"key 'resolution'", "outside the map extent"}},
      {"mode unknown",
       edit(kGoodYaml, "mode: trinary", "mode: fuzzy"),
       {"key 'mode'", "trinary, scale or raw", "fuzzy"}},
      {"negate 2", edit(kGoodYaml, "negate: 0", "negate: 2"), {"key 'negate'", "0 or 1", "'2'"}},
      {"unknown key", kGoodYaml + "frame: map\n", {"key 'frame'", "unknown key"}},
      {"all unknown", edit(kGoodYaml, "room.pgm", "unknown.pgm"), {"key 'image'", "all unknown", "free_thresh 0.196"}},
      {"a list", "- image: room.pgm\n", {"must be a YAML mapping"}},
      {"not YAML", "image: [room.pgm\n", {"not valid YAML"}},
  };
}

std::vector<Case> bad_side_files() {
  const std::string start = "start_area: [[2.5, 1.75], [3.5, 1.75], [3.5, 2.25], [2.5, 2.25]]";
  const std::string cabinet = "[[1.0, 1.0], [2.0, 1.0], [2.0, 1.5], [1.0, 1.5]]";
  return {
      {"start area off the map",
       edit(kGoodSide, start, "start_area: [[2.5, 1.75], [5.5, 1.75], [3.5, 2.25]]"),
       {"key 'start_area[1]'", "(5.5, 1.75) is off the map", "x 0..4, y 0..3"}},
      {"start area below the map",
       edit(kGoodSide, start, "start_area: [[2.5, -1], [3.5, -1], [3.5, 2.25]]"),
       {"key 'start_area[0]'", "(2.5, -1) is off the map"}},
      {"start area on a wall",
       edit(kGoodSide, start, "start_area: [[3.5, 0.0], [4.0, 0.0], [4.0, 0.5], [3.5, 0.5]]"),
       {"key 'start_area'", "(3.75, 0.25) is not a free cell"}},
      {"start area of two corners",
       edit(kGoodSide, start, "start_area: [[2.5, 1.75], [3.5, 1.75]]"),
       {"key 'start_area'", "at least 3 corners"}},
      {"start area corner repeated",
       edit(kGoodSide, start, "start_area: [[2.5, 1.75], [2.5, 1.75], [3.5, 2.25]]"),
       {"key 'start_area[1]'", "zero-length side"}},
      {"cabinet not drawn",
       edit(kGoodSide, cabinet, "[[2.5, 2.0], [3.0, 2.0], [3.0, 2.5], [2.5, 2.5]]"),
       {"key 'cabinets[0]'", "not drawn in the image", "(2.75, 2.25)"}},
      {"cabinet corner not a number",
       edit(kGoodSide, cabinet, "[[1.0, one], [2.0, 1.0], [2.0, 1.5]]"),
       {"key 'cabinets[0].corners[0][1]'", "'one'"}},
      {"cabinet without corners",
       edit(kGoodSide, "{corners: " + cabinet + "}", "{front: [1, 1]}"),
       {"key 'cabinets[0]'", "{corners: [[x, y], ...]}"}},
      {"door on a wall",
       edit(kGoodSide, "[[2.5, 0.5], [3.0, 0.5], [3.0, 0.6], [2.5, 0.6]]",
            "[[0.0, 1.0], [0.5, 1.0], [0.5, 1.5], [0.0, 1.5]]"),
       {"key 'doors[0]'", "(0.25, 1.25) is an occupied cell"}},
      {"unknown key", kGoodSide + "exits: []\n", {"key 'exits'", "unknown key"}},
      {"cabinets not a list",
       edit(kGoodSide, "cabinets:\n  - {corners: " + cabinet + "}", "cabinets: 3"),
       {"key 'cabinets'", "must be a list"}},
  };
}

}  // namespace

TEST_CASE("bad grid maps: the good one loads, each bad one is refused naming the file, the key and the value",
          "[bad_input]") {
  write_file("room.pgm", pgm(kRoom));
  write_file("unknown.pgm", pgm({"????", "????"}));
  write_file("not_an_image.pgm", "hello\n");
  const std::string yaml = write_file("room.yaml", kGoodYaml);
  const std::string side = write_file("room.side.yaml", kGoodSide);
  {
    const auto m = pp::map::load_map(yaml, side);
    INFO((m.ok() ? "" : m.error()));
    REQUIRE(m.ok());
    CHECK(m->cabinets.size() == 1);
    CHECK(m->doors.size() == 1);
    CHECK(m->start_area.has_value());
  }
  bad_input::check_cases(bad_grid_yaml(), "bad_grid", ".yaml", ": ", [](const std::string& path) {
    const auto m = pp::map::load_grid_map(path, "");
    REQUIRE_FALSE(m.ok());
    return m.error();
  });
  bad_input::check_cases(bad_side_files(), "bad_side", ".yaml", ": ", [&](const std::string& path) {
    const auto m = pp::map::load_grid_map(yaml, path);
    REQUIRE_FALSE(m.ok());
    return m.error();
  });
}

TEST_CASE("a side file is refused beside a JSON map, and a missing side file is named", "[bad_input]") {
  write_file("room.pgm", pgm(kRoom));
  const std::string yaml = write_file("room.yaml", kGoodYaml);
  const std::string json =
      write_file("tiny.json", R"({"points": [{"x": 0, "y": 0}, {"x": 1, "y": 0}], "walls": [[0, 1]]})");
  const auto j = pp::map::load_map(json, yaml);
  REQUIRE_FALSE(j.ok());
  CHECK(j.error().find("a side file belongs to a grid map") != std::string::npos);
  const auto s = pp::map::load_map(yaml, bad_input::temp_dir() + "/nowhere.side.yaml");
  REQUIRE_FALSE(s.ok());
  CHECK(s.error() == bad_input::temp_dir() + "/nowhere.side.yaml: cannot open the side file");
}
