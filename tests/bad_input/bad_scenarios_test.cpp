// Bad scenarios: out-of-range times, sizes, speeds and angles, duplicate keys, starts that are not on
// the free floor, files that are not files, and the kinds already refused. Each is written to a file
// and given to load_scenario (and, for a start that overlaps an object at t = 0, to World::create),
// which must refuse it naming the file and the key.
#include <catch2/catch.hpp>

#include "bad_files.hpp"
#include "map/map.hpp"
#include "scenario/scenario.hpp"
#include "sim/world.hpp"

using bad_input::Case;
using bad_input::edit;
using bad_input::write_file;

namespace {

const std::string kMaps = std::string(PICOPILOT_SOURCE_DIR) + "/maps";

// Every key once, on the shipped hospital (found through the maps folder).
const std::string kGood = R"(map: hospital.json
mission: hospital
cabinets: [0, 3, 1]
start: {x: 3.25, y: -2.5, theta: 1.57}
time_limit_s: 600
seed: 1
boxes: [{x: 2.0, y: 1.0, theta: 0.0, length: 0.4, width: 0.4}]
actors: [{length: 0.3, width: 0.3, velocity: 0.5, trigger_radius: 1.0, repeat: true, init_pose: [2.0, 0.0, 0.0], final_pose: [2.0, 2.0, 0.0]}]
people: [{radius: 0.25, velocity: 0.6, start_s: 5, waypoints: [[3.0, 0.0], [3.0, 4.0]]}]
doors: [{index: 0, closed_from_s: 30.0}, {index: 2, closed_at_start: true, open_from_s: 45}]
faults: [{kind: laser_dropout, from_s: 10.0, to_s: 11.0}, {kind: odom_jump, from_s: 20, magnitude: 0.3}]
)";

// The shipped escape room 2: a room with a corridor out, so that its bounding box has floor outside.
const std::string kEscape = R"(map: escape_room_2.json
mission: escape
start: {x: 2.9, y: 2.6, theta: 0.6}
finish_line: [[0.3, -3.0], [0.9, -3.0]]
time_limit_s: 300
seed: 2
)";

Case bad(const std::string& name, const std::string& from, const std::string& to, std::vector<std::string> expect) {
  return {name, edit(kGood, from, to), std::move(expect)};
}

// Long on purpose: one table of every bad scenario, each case a line or two with the error it must give.
// NOLINTNEXTLINE(readability-function-size)
std::vector<Case> bad_scenarios() {
  const std::string box = "boxes: [{x: 2.0, y: 1.0, theta: 0.0, length: 0.4, width: 0.4}]";
  const std::string actor = "velocity: 0.5, trigger_radius: 1.0";
  const std::string person = "radius: 0.25, velocity: 0.6, start_s: 5";
  return {
      // Times: a documented range [0, 1e6] s, so that no time overflows int64 nanoseconds.
      bad("time limit 1e300 s (the hang)", "time_limit_s: 600", "time_limit_s: 1e300",
          {"'time_limit_s'", "(0, 1e+06] s", "1e+300"}),
      bad("time limit 1e10 s", "time_limit_s: 600", "time_limit_s: 1e10", {"'time_limit_s'", "(0, 1e+06] s"}),
      bad("time limit just past 1e6 s", "time_limit_s: 600", "time_limit_s: 1000001", {"'time_limit_s'", "1e+06"}),
      bad("time limit 0", "time_limit_s: 600", "time_limit_s: 0", {"'time_limit_s'", "(0, 1e+06] s, not 0"}),
      bad("time limit negative", "time_limit_s: 600", "time_limit_s: -5", {"'time_limit_s'", "not -5"}),
      bad("time limit .inf", "time_limit_s: 600", "time_limit_s: .inf", {"'time_limit_s'", "finite"}),
      bad("time limit .nan", "time_limit_s: 600", "time_limit_s: .nan", {"'time_limit_s'", "finite"}),
      bad("time limit 1e400", "time_limit_s: 600", "time_limit_s: 1e400", {"'time_limit_s'", "finite"}),
      bad("time limit text", "time_limit_s: 600", "time_limit_s: long", {"'time_limit_s'", "number"}),
      bad("time limit a list", "time_limit_s: 600", "time_limit_s: [600]", {"'time_limit_s'", "number"}),
      bad("door closed from 1e10 s", "closed_from_s: 30.0", "closed_from_s: 1e10",
          {"'doors[0].closed_from_s'", "[0, 1e+06] s"}),
      bad("door closed from 1e300 s", "closed_from_s: 30.0", "closed_from_s: 1e300",
          {"'doors[0].closed_from_s'", "1e+300"}),
      bad("door closed from -1 s", "closed_from_s: 30.0", "closed_from_s: -1", {"'doors[0].closed_from_s'", "not -1"}),
      bad("door open from 1e10 s", "open_from_s: 45", "open_from_s: 1e10", {"'doors[1].open_from_s'", "[0, 1e+06] s"}),
      bad("fault from 1e10 s", "from_s: 10.0, to_s: 11.0", "from_s: 1e10, to_s: 2e10",
          {"'faults[0].from_s'", "[0, 1e+06] s"}),
      bad("fault until 1e10 s", "to_s: 11.0", "to_s: 1e10", {"'faults[0].to_s'", "[0, 1e+06] s"}),
      bad("fault until 1e300 s", "to_s: 11.0", "to_s: 1e300", {"'faults[0].to_s'", "1e+300"}),
      bad("fault from -1 s", "from_s: 10.0", "from_s: -1", {"'faults[0].from_s'", "not -1"}),
      bad("fault ends before it starts", "to_s: 11.0", "to_s: 9", {"'faults[0].to_s'", "must be >= from_s"}),
      bad("fault without from_s", "from_s: 20, magnitude", "magnitude", {"'faults[1].from_s'", "missing"}),
      bad("person starts at 1e10 s", "start_s: 5", "start_s: 1e10", {"'people[0].start_s'", "[0, 1e+06] s"}),
      bad("person starts at -1 s", "start_s: 5", "start_s: -1", {"'people[0].start_s'", "not -1"}),
      // Sizes, speeds, radii, distances, angles, magnitudes.
      bad("box of 1e300 m", "length: 0.4, width: 0.4}]", "length: 1e300, width: 0.4}]",
          {"'boxes[0].length'", "(0, 10] m", "1e+300"}),
      bad("box 1e300 m wide", "length: 0.4, width: 0.4}]", "length: 0.4, width: 1e300}]",
          {"'boxes[0].width'", "(0, 10] m"}),
      bad("box 11 m long", "length: 0.4, width: 0.4}]", "length: 11, width: 0.4}]",
          {"'boxes[0].length'", "(0, 10] m, not 11"}),
      bad("box of zero width", "length: 0.4, width: 0.4}]", "length: 0.4, width: 0}]", {"'boxes[0].width'", "not 0"}),
      bad("box of negative length", "length: 0.4, width: 0.4}]", "length: -1, width: 0.4}]",
          {"'boxes[0].length'", "not -1"}),
      bad("box theta 1e300", "theta: 0.0, length: 0.4", "theta: 1e300, length: 0.4",
          {"'boxes[0].theta'", "[-6.28319, 6.28319] rad"}),
      bad("box theta 7", "theta: 0.0, length: 0.4", "theta: 7, length: 0.4", {"'boxes[0].theta'", "not 7"}),
      bad("box far away", "x: 2.0, y: 1.0, theta: 0.0", "x: 1e300, y: 1.0, theta: 0.0",
          {"'boxes[0]'", "outside the map"}),
      bad("box without y", "x: 2.0, y: 1.0, theta: 0.0", "x: 2.0, theta: 0.0", {"'boxes[0].y'", "missing"}),
      bad("box with an unknown key", "theta: 0.0, length: 0.4", "theta: 0.0, height: 2, length: 0.4",
          {"'boxes[0].height'", "unknown key"}),
      bad("boxes a mapping", box, "boxes: {x: 2.0, y: 1.0}", {"'boxes'", "must be a list"}),
      bad("box a number", box, "boxes: [3]", {"'boxes[0]'", "mapping"}),
      bad("actor at 1e300 m/s", actor, "velocity: 1e300, trigger_radius: 1.0",
          {"'actors[0].velocity'", "(0, 5] m/s", "1e+300"}),
      bad("actor at 6 m/s", actor, "velocity: 6, trigger_radius: 1.0", {"'actors[0].velocity'", "not 6"}),
      bad("actor standing still", actor, "velocity: 0, trigger_radius: 1.0", {"'actors[0].velocity'", "not 0"}),
      bad("actor 1e6 m long", "length: 0.3, width: 0.3, velocity", "length: 1e6, width: 0.3, velocity",
          {"'actors[0].length'", "(0, 10] m"}),
      bad("actor of negative width", "length: 0.3, width: 0.3, velocity", "length: 0.3, width: -0.3, velocity",
          {"'actors[0].width'", "not -0.3"}),
      bad("actor trigger radius 1e300", actor, "velocity: 0.5, trigger_radius: 1e300",
          {"'actors[0].trigger_radius'", "[0, 200] m"}),
      bad("actor trigger radius -1", actor, "velocity: 0.5, trigger_radius: -1",
          {"'actors[0].trigger_radius'", "not -1"}),
      bad("actor init theta 1e300", "init_pose: [2.0, 0.0, 0.0]", "init_pose: [2.0, 0.0, 1e300]",
          {"'actors[0].init_pose[2]'", "rad"}),
      bad("actor final theta -10", "final_pose: [2.0, 2.0, 0.0]", "final_pose: [2.0, 2.0, -10]",
          {"'actors[0].final_pose[2]'", "not -10"}),
      bad("actor starts outside the map", "init_pose: [2.0, 0.0, 0.0]", "init_pose: [200.0, 0.0, 0.0]",
          {"'actors[0].init_pose'", "outside the map"}),
      bad("actor pose of two numbers", "init_pose: [2.0, 0.0, 0.0]", "init_pose: [2.0, 0.0]",
          {"'actors[0].init_pose'", "[x, y, theta]"}),
      bad("actor repeat 3", "repeat: true", "repeat: 3", {"'actors[0].repeat'", "true or false"}),
      bad("actor without final pose", ", final_pose: [2.0, 2.0, 0.0]", "", {"'actors[0].final_pose'", "missing"}),
      bad("person of radius 1e6", person, "radius: 1e6, velocity: 0.6, start_s: 5", {"'people[0].radius'", "(0, 2] m"}),
      bad("person of radius 2.5", person, "radius: 2.5, velocity: 0.6, start_s: 5", {"'people[0].radius'", "not 2.5"}),
      bad("person of radius 0", person, "radius: 0, velocity: 0.6, start_s: 5", {"'people[0].radius'", "not 0"}),
      bad("person at 1e300 m/s", person, "radius: 0.25, velocity: 1e300, start_s: 5",
          {"'people[0].velocity'", "(0, 5] m/s"}),
      bad("person waypoint outside the map", "[3.0, 4.0]]", "[3.0, 40.0]]",
          {"'people[0].waypoints[1]'", "outside the map"}),
      bad("person waypoints empty", "waypoints: [[3.0, 0.0], [3.0, 4.0]]", "waypoints: []",
          {"'people[0].waypoints'", "is empty"}),
      bad("person without waypoints", ", waypoints: [[3.0, 0.0], [3.0, 4.0]]", "",
          {"'people[0].waypoints'", "missing"}),
      bad("person waypoint of three numbers", "[3.0, 4.0]]", "[3.0, 4.0, 1.0]]",
          {"'people[0].waypoints[1]'", "[x, y]"}),
      bad("door closes within 1e300 m", "closed_from_s: 30.0", "close_within_m: 1e300",
          {"'doors[0].close_within_m'", "[0, 200] m"}),
      bad("door index 99", "index: 0, closed", "index: 99, closed", {"'doors[0].index'", "does not exist"}),
      bad("door index -1", "index: 0, closed", "index: -1, closed", {"'doors[0].index'", "does not exist"}),
      bad("door index 1.5", "index: 0, closed", "index: 1.5, closed", {"'doors[0].index'", "integer"}),
      bad("door index huge", "index: 0, closed", "index: 99999999999999999999, closed",
          {"'doors[0].index'", "integer"}),
      bad("door given twice", "index: 2, closed_at_start", "index: 0, closed_at_start",
          {"'doors[1].index'", "already has an entry"}),
      bad("door that does nothing", "{index: 0, closed_from_s: 30.0}", "{index: 0}", {"'doors[0]'", "does nothing"}),
      bad("door closed and open at once", "open_from_s: 45", "open_from_s: 45, closed_from_s: 45",
          {"'doors[1]'", "both 45"}),
      bad("fault magnitude 1e300", "magnitude: 0.3", "magnitude: 1e300", {"'faults[1].magnitude'", "[-1000, 1000]"}),
      bad("fault magnitude -1e6", "magnitude: 0.3", "magnitude: -1e6", {"'faults[1].magnitude'", "not -1e+06"}),
      bad("fault of an unknown kind", "kind: laser_dropout", "kind: meteor",
          {"'faults[0].kind'", "unknown fault 'meteor'"}),
      bad("fault without kind", "{kind: laser_dropout, from_s", "{from_s", {"'faults[0].kind'", "missing"}),
      // Seeds: 0 to 2^64-1, as --seed.
      bad("seed -1", "seed: 1", "seed: -1", {"'seed'", "0 to 2^64-1"}),
      bad("seed past 2^64", "seed: 1", "seed: 99999999999999999999", {"'seed'", "0 to 2^64-1"}),
      bad("seed 2^64", "seed: 1", "seed: 18446744073709551616", {"'seed'", "0 to 2^64-1"}),
      bad("seed 1.5", "seed: 1", "seed: 1.5", {"'seed'", "0 to 2^64-1"}),
      bad("seed text", "seed: 1", "seed: lucky", {"'seed'", "0 to 2^64-1"}),
      // Duplicate keys: yaml-cpp keeps both and the first would win silently.
      bad("seed given twice", "seed: 1", "seed: 1\nseed: 2", {"'seed'", "given twice (line 7"}),
      bad("mission given twice", "mission: hospital", "mission: hospital\nmission: escape",
          {"'mission'", "given twice"}),
      bad("start.x given twice", "start: {x: 3.25,", "start: {x: 3.25, x: 1.0,", {"'start.x'", "given twice"}),
      bad("box x given twice", "boxes: [{x: 2.0,", "boxes: [{x: 2.0, x: 5.0,", {"'boxes[0].x'", "given twice"}),
      bad("fault kind given twice", "{kind: odom_jump,", "{kind: odom_jump, kind: kidnap,",
          {"'faults[1].kind'", "given twice"}),
      bad("door index given twice", "{index: 2,", "{index: 2, index: 3,", {"'doors[1].index'", "given twice"}),
      bad("time limit given twice", "time_limit_s: 600", "time_limit_s: 600\ntime_limit_s: 1",
          {"'time_limit_s'", "given twice"}),
      // The start: in range, and on the free floor.
      bad("start theta 1e300", "theta: 1.57}", "theta: 1e300}", {"'start.theta'", "[-6.28319, 6.28319] rad", "1e+300"}),
      bad("start theta -7", "theta: 1.57}", "theta: -7}", {"'start.theta'", "not -7"}),
      bad("start x 1e300", "x: 3.25, y: -2.5", "x: 1e300, y: -2.5", {"'start'", "outside the map"}),
      bad("start outside the map", "x: 3.25, y: -2.5", "x: 30, y: -2.5", {"'start'", "outside the map"}),
      bad("start inside cabinet 1 (its sides meet the footprint)", "x: 3.25, y: -2.5, theta: 1.57",
          "x: 2.1, y: -2.6, theta: 0", {"'start'", "the robot at (2.1, -2.6, 0) overlaps a wall or cabinet"}),
      bad("start on cabinet 0", "x: 3.25, y: -2.5, theta: 1.57", "x: 6.1, y: -3.0, theta: 0",
          {"'start'", "overlaps a wall or cabinet"}),
      bad("start on the outer wall", "x: 3.25, y: -2.5", "x: 0.05, y: -2.5", {"'start'", "overlaps a wall or cabinet"}),
      bad("start x .nan", "x: 3.25, y: -2.5", "x: .nan, y: -2.5", {"'start.x'", "finite"}),
      bad("start without theta", ", theta: 1.57}", "}", {"'start.theta'", "missing"}),
      bad("start with z", "theta: 1.57}", "theta: 1.57, z: 0}", {"'start.z'", "unknown key"}),
      bad("start a list", "start: {x: 3.25, y: -2.5, theta: 1.57}", "start: [3.25, -2.5, 1.57]", {"'start'", "random"}),
      bad("start randomly", "start: {x: 3.25, y: -2.5, theta: 1.57}", "start: randomly", {"'start'", "random"}),
      {"start outside the escape room, inside its bounding box",
       edit(kEscape, "x: 2.9, y: 2.6", "x: 3.3, y: -2.0"),
       {"'start'", "is not inside the walls of", "escape_room_2.json", "directions from it meet no wall"}},
      {"start outside the escape room's corner",
       edit(kEscape, "x: 2.9, y: 2.6", "x: 2.0, y: -0.6"),
       {"'start'", "is not inside the walls"}},
      // The rest of the file.
      bad("unknown top-level key", "seed: 1", "seed: 1\nweather: rain", {"'weather'", "unknown key"}),
      bad("mission party", "mission: hospital", "mission: party", {"'mission'", "hospital, escape or drive"}),
      bad("mission missing", "mission: hospital\n", "", {"'mission'", "missing"}),
      bad("map missing", "map: hospital.json\n", "", {"'map'", "missing"}),
      bad("map not found", "map: hospital.json", "map: nowhere.json", {"'map'", "'nowhere.json' not found"}),
      bad("map is a folder", "map: hospital.json", "map: scenarios", {"'map'", "not found"}),
      bad("map is a device", "map: hospital.json", "map: /dev/zero", {"'map'", "not found"}),
      // A grid map's side file (issue 17).
      bad("map_side not found", "map: hospital.json", "map: hospital_grid.yaml\nmap_side: nowhere.side.yaml",
          {"'map_side'", "'nowhere.side.yaml' not found"}),
      bad("map_side beside a JSON map", "map: hospital.json", "map: hospital.json\nmap_side: hospital_grid.side.yaml",
          {"'map_side'", "a side file belongs to a grid map"}),
      bad("grid map without its side file", "map: hospital.json", "map: hospital_grid.yaml",
          {"'cabinets[0]'", "cabinet 0 does not exist (map has none)"}),
      bad("map_side that is not a side file", "map: hospital.json",
          "map: hospital_grid.yaml\nmap_side: scenarios/hospital_demo.yaml",
          {"'map_side'", "hospital_demo.yaml: key 'map'", "unknown key (a side file has cabinets, doors, start_area)"}),
      bad("cabinet 99", "cabinets: [0, 3, 1]", "cabinets: [0, 99, 1]", {"'cabinets[1]'", "does not exist"}),
      bad("cabinets empty", "cabinets: [0, 3, 1]", "cabinets: []", {"'cabinets'", "is empty"}),
      bad("finish line in a hospital", "seed: 1", "seed: 1\nfinish_line: [[0, 0], [1, 0]]",
          {"'finish_line'", "only for mission escape"}),
      {"escape without a finish line",
       edit(kEscape, "finish_line: [[0.3, -3.0], [0.9, -3.0]]\n", ""),
       {"'finish_line'", "missing"}},
      {"finish line of zero length",
       edit(kEscape, "[[0.3, -3.0], [0.9, -3.0]]", "[[0.3, -3.0], [0.3, -3.0]]"),
       {"'finish_line'", "zero length"}},
      {"not YAML", "map: [hospital.json\nmission: {", {"not valid YAML"}},
      {"a list, not a mapping", "- 1\n- 2\n", {"a scenario must be a mapping"}},
      {"empty file", "", {"a scenario must be a mapping"}},
  };
}

std::string load_error(const std::string& path) {
  const auto s = pp::scenario::load_scenario(path, kMaps);
  REQUIRE_FALSE(s.ok());
  return s.error();
}

// The world made from a scenario text (the start's overlap with objects is its check).
pp::Result<pp::sim::World> world_of(const std::string& name, const std::string& text) {
  const auto s = pp::scenario::load_scenario(write_file(name, text), kMaps);
  INFO((s.ok() ? "" : s.error()));
  REQUIRE(s.ok());
  const auto m = pp::map::load_map(s->map_path);
  REQUIRE(m.ok());
  return pp::sim::World::create(*m, *s, pp::sim::SimParams{});
}

}  // namespace

TEST_CASE("bad scenarios: the good ones load, each bad one is refused naming the file and the key", "[bad_input]") {
  for (const auto& [name, text] : {std::pair{"good.yaml", kGood}, std::pair{"good_escape.yaml", kEscape}}) {
    const auto s = pp::scenario::load_scenario(write_file(name, text), kMaps);
    INFO((s.ok() ? "" : s.error()));
    REQUIRE(s.ok());
  }
  // The ranges' ends are allowed.
  CHECK(pp::scenario::load_scenario(write_file("edges.yaml", edit(edit(kGood, "time_limit_s: 600", "time_limit_s: 1e6"),
                                                                  "seed: 1", "seed: 18446744073709551615")),
                                    kMaps)
            .ok());
  bad_input::check_cases(bad_scenarios(), "bad_scenario", ".yaml", ": ", load_error);
}

TEST_CASE("bad scenarios: only regular files below 16 MiB are read", "[bad_input]") {
  bad_input::check_file_kinds("scenario", ".yaml", load_error);
  SECTION("no such file") {
    CHECK(load_error("/nonexistent/x.yaml") == "/nonexistent/x.yaml: cannot open the scenario file");
  }
  SECTION("a start inside a cabinet larger than the robot") {
    const std::string map =
        write_file("big_cabinet.json", R"({"points": [{"x": 0, "y": 0}, {"x": 6, "y": 0}, {"x": 6, "y": 6},
      {"x": 0, "y": 6}, {"x": 1, "y": 1}, {"x": 3, "y": 1}, {"x": 3, "y": 3}, {"x": 1, "y": 3}],
      "walls": [[0, 1], [1, 2], [2, 3], [3, 0]], "cabinets": [[[4, 5], [5, 6], [6, 7], [7, 4]]]})");
    const std::string text = "map: " + map + "\nmission: drive\nstart: {x: 2, y: 2, theta: 0}\n";
    CHECK(
        load_error(write_file("in_cabinet.yaml", text)).find("key 'start': the robot at (2, 2) is inside cabinet 0") !=
        std::string::npos);
    CHECK(pp::scenario::load_scenario(write_file("beside_cabinet.yaml", edit(text, "x: 2, y: 2", "x: 4.5, y: 4.5")),
                                      kMaps)
              .ok());
  }
  SECTION("a map with a stray point far away") {
    const std::string map = write_file("far.json", R"({"points": [{"x": 0, "y": 0}, {"x": 4, "y": 0}, {"x": 4, "y": 4},
      {"x": 1e6, "y": 4}], "walls": [[0, 1], [1, 2], [2, 0]]})");
    const std::string error =
        load_error(write_file("far.yaml", "map: " + map + "\nmission: drive\nstart: {x: 3, y: 1, theta: 0}\n"));
    CHECK(error.find("key 'map': " + map + ": key 'points[3].x': 1e+06 is outside the map extent (|x| <= 100 m)") !=
          std::string::npos);
  }
}

TEST_CASE("bad scenarios: a start on a box, person or actor at t = 0 is refused by World::create", "[bad_input]") {
  const std::string start = "start: {x: 3.25, y: -2.5, theta: 1.57}";
  REQUIRE(world_of("world_good.yaml", kGood).ok());
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"a box under the robot", edit(kGood, "boxes: [{x: 2.0, y: 1.0,", "boxes: [{x: 3.25, y: -2.5,")},
      {"a box touching the robot", edit(kGood, "boxes: [{x: 2.0, y: 1.0,", "boxes: [{x: 3.25, y: -2.25,")},
      {"a person on the start", edit(kGood, "waypoints: [[3.0, 0.0]", "waypoints: [[3.3, -2.5]")},
      {"an actor on the start", edit(kGood, "init_pose: [2.0, 0.0, 0.0]", "init_pose: [3.25, -2.6, 0.0]")},
  };
  int n = 0;
  for (const auto& [name, text] : cases) {
    DYNAMIC_SECTION("world " << ++n << ": " << name) {
      const auto w = world_of("world_" + std::to_string(n) + ".yaml", text);
      REQUIRE_FALSE(w.ok());
      INFO(w.error());
      CHECK(w.error().find("world_" + std::to_string(n) +
                           ".yaml: key 'start': the robot at (3.25, -2.5, 1.57) overlaps") != std::string::npos);
    }
  }
  SECTION("start: random still finds a free pose") {
    CHECK(world_of("world_random.yaml", edit(kGood, start, "start: random")).ok());
  }
}
