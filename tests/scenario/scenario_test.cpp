// Scenario files: the shipped ones and the issue's example load with every value; each kind of
// mistake is rejected with a message naming the file and the key; map paths resolve as documented.
#include "scenario/scenario.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "map/escape_generator.hpp"

using pp::scenario::FaultKind;
using pp::scenario::Mission;
using pp::scenario::parse_scenario;

namespace {

const std::string kRoot = PICOPILOT_SOURCE_DIR;
const std::string kMaps = kRoot + "/maps";
const std::string kScenarios = kRoot + "/maps/scenarios";

// The issue's example, plus people, on the shipped hospital (found through maps_dir).
const char* kExample = R"(
map: hospital.json
mission: hospital
cabinets: [0, 3, 1]
start: {x: 3.25, y: -2.5, theta: 1.57}
time_limit_s: 600
seed: 1
boxes:  [{x: 2.0, y: 1.0, theta: 0.0, length: 0.4, width: 0.4}]
actors: [{length: 0.3, width: 0.3, velocity: 0.5, trigger_radius: 1.0, repeat: true,
          init_pose: [2.0, 0.0, 0.0], final_pose: [2.0, 2.0, 0.0]}]
people: [{radius: 0.25, velocity: 0.6, start_s: 5, waypoints: [[3.0, 0.0], [3.0, 4.0]]}]
doors:  [{index: 0, closed_from_s: 30.0}, {index: 2, closed_at_start: true, open_from_s: 45}]
faults: [{kind: laser_dropout, from_s: 10.0, to_s: 11.0}, {kind: odom_jump, from_s: 20, magnitude: 0.3}]
)";

std::string error_of(const std::string& yaml) {
  const auto r = parse_scenario(yaml, "x.yaml", kScenarios, kMaps);
  REQUIRE_FALSE(r.ok());
  return r.error();
}

// The example with one line replaced (the line starting with `key:`), or removed when `line` is empty.
std::string with(const std::string& key, const std::string& line) {
  std::string text = kExample;
  const auto at = text.find("\n" + key + ":");
  REQUIRE(at != std::string::npos);
  auto end = text.find('\n', at + 1);
  // Continuation lines (indented) belong to the key.
  while (end != std::string::npos && end + 1 < text.size() && text[end + 1] == ' ') end = text.find('\n', end + 1);
  text.replace(at + 1, end - at - 1, line);
  return text;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

}  // namespace

TEST_CASE("the issue's example loads with every value", "[scenario]") {
  const auto r = parse_scenario(kExample, "example.yaml", kScenarios, kMaps);
  INFO((r.ok() ? "" : r.error()));
  REQUIRE(r.ok());
  const auto& s = *r;
  CHECK(s.source == "example.yaml");
  CHECK(s.map_path == std::filesystem::weakly_canonical(kMaps + "/hospital.json").string());
  CHECK(s.mission == Mission::hospital);
  CHECK(s.cabinets == std::vector<int>{0, 3, 1});
  CHECK_FALSE(s.random_start);
  CHECK(s.start.x == 3.25);
  CHECK(s.start.y == -2.5);
  CHECK(s.start.theta == 1.57);
  CHECK_FALSE(s.finish_line.has_value());
  CHECK(s.time_limit_s == 600.0);
  CHECK(s.seed == 1);
  REQUIRE(s.boxes.size() == 1);
  CHECK(s.boxes[0].pose.x == 2.0);
  CHECK(s.boxes[0].length == 0.4);
  REQUIRE(s.actors.size() == 1);
  CHECK(s.actors[0].repeat);
  CHECK(s.actors[0].trigger_radius == 1.0);
  CHECK(s.actors[0].final_pose.y == 2.0);
  REQUIRE(s.people.size() == 1);
  CHECK(s.people[0].radius == 0.25);
  CHECK(s.people[0].velocity == 0.6);
  CHECK(s.people[0].start_s == 5.0);
  REQUIRE(s.people[0].waypoints.size() == 2);
  CHECK(s.people[0].waypoints[1].y == 4.0);
  REQUIRE(s.doors.size() == 2);
  CHECK(s.doors[0].index == 0);
  CHECK(s.doors[0].closed_from_s == 30.0);
  CHECK_FALSE(s.doors[0].open_from_s.has_value());
  CHECK_FALSE(s.doors[0].closed_at_start);
  CHECK(s.doors[1].closed_at_start);
  CHECK(s.doors[1].open_from_s == 45.0);
  REQUIRE(s.faults.size() == 2);
  CHECK(s.faults[0].kind == FaultKind::laser_dropout);
  CHECK(s.faults[0].from_s == 10.0);
  CHECK(s.faults[0].to_s == 11.0);
  CHECK(s.faults[1].kind == FaultKind::odom_jump);
  CHECK(s.faults[1].to_s == 20.0);  // an instant
  CHECK(s.faults[1].magnitude == 0.3);
}

TEST_CASE("defaults of optional keys", "[scenario]") {
  const auto r = parse_scenario("map: hospital.json\nmission: hospital\ncabinets: [2]\n", "d.yaml", kScenarios, kMaps);
  REQUIRE(r.ok());
  CHECK(r->random_start);  // the hospital has a start area
  CHECK(r->time_limit_s == 600.0);
  CHECK(r->seed == 1);
  CHECK(r->boxes.empty());
  CHECK(r->doors.empty());
  CHECK(r->faults.empty());
  const auto a = parse_scenario(
      "map: hospital.json\nmission: drive\nstart: {x: 3, y: 0, theta: 0}\n"
      "actors: [{init_pose: [3, 1, 0], final_pose: [3, 2, 0]}]\n"
      "boxes: [{x: 3, y: 3}]\npeople: [{waypoints: [[3, 4]]}]\n",
      "d.yaml", kScenarios, kMaps);
  REQUIRE(a.ok());
  CHECK(a->actors[0].length == 0.3);
  CHECK(a->actors[0].velocity == 0.5);
  CHECK_FALSE(a->actors[0].repeat);
  CHECK(a->boxes[0].pose.theta == 0.0);
  CHECK(a->boxes[0].width == 0.4);
  CHECK(a->people[0].radius == 0.2);
  CHECK(a->people[0].start_s == 0.0);
}

TEST_CASE("every shipped scenario loads", "[scenario]") {
  for (const char* name : {"hospital_demo", "escape_1", "escape_2", "drive_open", "drive_wall"}) {
    INFO(name);
    const auto r = pp::scenario::load_scenario(kScenarios + "/" + name + ".yaml", kMaps);
    INFO((r.ok() ? "" : r.error()));
    CHECK(r.ok());
  }
  const auto demo = pp::scenario::load_scenario(kScenarios + "/hospital_demo.yaml", "");
  REQUIRE(demo.ok());  // found next to the scenario, without maps_dir
  CHECK(demo->cabinets == std::vector<int>{1, 3, 6});
  CHECK(demo->random_start);
  const auto wall = pp::scenario::load_scenario(kScenarios + "/drive_wall.yaml", "");
  REQUIRE(wall.ok());
  CHECK(wall->mission == Mission::drive);
  CHECK(10.0 - wall->start.x == Approx(1.5));
  const auto esc = pp::scenario::load_scenario(kScenarios + "/escape_2.yaml", "");
  REQUIRE(esc.ok());
  REQUIRE(esc->finish_line.has_value());
  CHECK(esc->finish_line->a.y == -3.0);
}

TEST_CASE("invalid scenarios are rejected naming file and key", "[scenario]") {
  SECTION("not YAML") { CHECK(error_of("map: [1, 2\n").rfind("x.yaml: line ", 0) == 0); }
  SECTION("not a mapping") {
    CHECK(error_of("- 1\n- 2\n") == "x.yaml: a scenario must be a mapping of keys, not a list");
  }
  SECTION("unknown key") {
    CHECK(error_of(std::string(kExample) + "colour: red\n") ==
          "x.yaml: key 'colour': unknown key (allowed: map, map_side, mission, cabinets, start, finish_line, "
          "time_limit_s, "
          "seed, boxes, actors, people, doors, faults)");
  }
  SECTION("missing map") {
    CHECK(error_of(with("map", "")) == "x.yaml: key 'map': missing (the map file, e.g. map: hospital.json)");
  }
  SECTION("map not found") {
    CHECK(error_of(with("map", "map: nowhere.json")) == "x.yaml: key 'map': 'nowhere.json' not found (looked for " +
                                                            kScenarios + "/nowhere.json, " + kMaps + "/nowhere.json)");
  }
  SECTION("bad map") {
    const std::string dir = std::string(SCENARIO_TEST_DIR) + "/bad_map";
    std::filesystem::create_directories(dir);
    write(dir + "/broken.json", R"({"points": [{"x": 0, "y": 0}], "walls": [[0, 1]]})");
    const auto r =
        parse_scenario("map: broken.json\nmission: drive\nstart: {x: 0, y: 0, theta: 0}\n", "x.yaml", dir, "");
    REQUIRE_FALSE(r.ok());
    CHECK(r.error() ==
          "x.yaml: key 'map': " + dir + "/broken.json: key 'walls[0][1]': point 1 does not exist (points has 0..0)");
  }
  SECTION("missing mission") {
    CHECK(error_of(with("mission", "")) == "x.yaml: key 'mission': missing (hospital, escape or drive)");
  }
  SECTION("unknown mission") {
    CHECK(error_of(with("mission", "mission: party")) ==
          "x.yaml: key 'mission': must be hospital, escape or drive, not 'party'");
  }
  SECTION("cabinet out of range") {
    CHECK(error_of(with("cabinets", "cabinets: [0, 3, 9]")) ==
          "x.yaml: key 'cabinets[2]': cabinet 9 does not exist (map has 0..6)");
  }
  SECTION("cabinet not an integer") {
    CHECK(error_of(with("cabinets", "cabinets: [0, 1.5]")) ==
          "x.yaml: key 'cabinets[1]': must be an integer, not '1.5'");
  }
  SECTION("cabinets missing for hospital") {
    CHECK(error_of(with("cabinets", "")) ==
          "x.yaml: key 'cabinets': missing (the visit order, e.g. cabinets: [0, 3, 1])");
  }
  SECTION("cabinets empty") {
    CHECK(error_of(with("cabinets", "cabinets: []")) ==
          "x.yaml: key 'cabinets': is empty (give the visit order, e.g. [0, 3, 1])");
  }
  SECTION("cabinets on an escape") {
    CHECK(error_of(with("mission", "mission: escape")) == "x.yaml: key 'cabinets': only for mission hospital");
  }
  SECTION("escape without finish line") {
    CHECK(error_of(
              with("cabinets", "").replace(std::string(kExample).find("mission: hospital"), 17, "mission: escape")) ==
          "x.yaml: key 'finish_line': missing (mission escape needs finish_line: [[x0, y0], [x1, y1]])");
  }
  SECTION("finish line on a hospital run") {
    CHECK(error_of(std::string(kExample) + "finish_line: [[0, 0], [1, 0]]\n") ==
          "x.yaml: key 'finish_line': only for mission escape");
  }
  SECTION("start not a number") {
    CHECK(error_of(with("start", "start: {x: 3.25, y: abc, theta: 0}")) ==
          "x.yaml: key 'start.y': must be a number, not 'abc'");
  }
  SECTION("start quoted number") {
    CHECK(error_of(with("start", "start: {x: \"3.25\", y: 0, theta: 0}")) ==
          "x.yaml: key 'start.x': must be a number, not the text \"3.25\"");
  }
  SECTION("start NaN") {
    CHECK(error_of(with("start", "start: {x: .nan, y: 0, theta: 0}")) ==
          "x.yaml: key 'start.x': must be finite, not .nan");
  }
  SECTION("start missing theta") {
    CHECK(error_of(with("start", "start: {x: 3.25, y: -2.5}")) == "x.yaml: key 'start.theta': missing");
  }
  SECTION("start unknown key") {
    CHECK(error_of(with("start", "start: {x: 3.25, y: -2.5, theta: 0, z: 1}")) ==
          "x.yaml: key 'start.z': unknown key (allowed: x, y, theta)");
  }
  SECTION("start outside the map") {
    CHECK(error_of(with("start", "start: {x: 30, y: 0, theta: 0}")) ==
          "x.yaml: key 'start': (30, 0) is outside the map (x 0..6.7, y -3.7..6.7)");
  }
  SECTION("start inside a wall") {
    CHECK(error_of(with("start", "start: {x: 2.45, y: -2.5, theta: 0}"))
              .rfind("x.yaml: key 'start': the robot at (2.45, -2.5, 0) overlaps a wall or cabinet", 0) == 0);
  }
  SECTION("random start without a start area") {
    const std::string dir = std::string(SCENARIO_TEST_DIR) + "/bare_map";
    std::filesystem::create_directories(dir);
    write(dir + "/bare.json",
          R"({"points": [{"x": 0, "y": 0}, {"x": 2, "y": 0}, {"x": 2, "y": 2}], "walls": [[0, 1], [1, 2]]})");
    const auto a = parse_scenario("map: bare.json\nmission: drive\nstart: random\n", "x.yaml", dir, "");
    REQUIRE_FALSE(a.ok());
    CHECK(a.error() == "x.yaml: key 'start': 'random' needs a start_area in the map (" + dir +
                           "/bare.json has none); give start: {x: .., y: .., theta: ..}");
    const auto b = parse_scenario("map: bare.json\nmission: drive\n", "x.yaml", dir, "");
    REQUIRE_FALSE(b.ok());
    CHECK(b.error() == "x.yaml: key 'start': missing, so 'random', needs a start_area in the map (" + dir +
                           "/bare.json has none); give start: {x: .., y: .., theta: ..}");
  }
  SECTION("time limit must be positive") {
    CHECK(error_of(with("time_limit_s", "time_limit_s: 0")) ==
          "x.yaml: key 'time_limit_s': must be in (0, 1e+06] s, not 0");
  }
  SECTION("seed must be a non-negative integer") {
    CHECK(error_of(with("seed", "seed: -3")) == "x.yaml: key 'seed': must be an integer from 0 to 2^64-1, not '-3'");
  }
  SECTION("box with a negative size") {
    CHECK(error_of(with("boxes", "boxes: [{x: 2.0, y: 1.0, length: -1}]")) ==
          "x.yaml: key 'boxes[0].length': must be in (0, 10] m, not -1");
  }
  SECTION("box missing y") {
    CHECK(error_of(with("boxes", "boxes: [{x: 2.0}]")) == "x.yaml: key 'boxes[0].y': missing");
  }
  SECTION("boxes not a list") {
    CHECK(error_of(with("boxes", "boxes: {x: 2.0, y: 1.0}")) == "x.yaml: key 'boxes': must be a list, not a mapping");
  }
  SECTION("actor pose of the wrong size") {
    CHECK(error_of(with("actors", "actors: [{init_pose: [2.0, 0.0], final_pose: [2.0, 2.0, 0.0]}]")) ==
          "x.yaml: key 'actors[0].init_pose': must be a pose [x, y, theta], not a list of 2");
  }
  SECTION("actor repeat not a boolean") {
    CHECK(error_of(with("actors", "actors: [{repeat: 3, init_pose: [2, 0, 0], final_pose: [2, 2, 0]}]")) ==
          "x.yaml: key 'actors[0].repeat': must be true or false, not '3'");
  }
  SECTION("person without waypoints") {
    CHECK(error_of(with("people", "people: [{radius: 0.2}]")) ==
          "x.yaml: key 'people[0].waypoints': missing ([[x, y], ...])");
  }
  SECTION("person waypoint outside the map") {
    CHECK(error_of(with("people", "people: [{waypoints: [[3, 0], [3, 40]]}]")) ==
          "x.yaml: key 'people[0].waypoints[1]': (3, 40) is outside the map (x 0..6.7, y -3.7..6.7)");
  }
  SECTION("door index out of range") {
    CHECK(error_of(with("doors", "doors: [{index: 10, closed_from_s: 30.0}]")) ==
          "x.yaml: key 'doors[0].index': door 10 does not exist (map has 0..9)");
  }
  SECTION("door listed twice") {
    CHECK(error_of(with("doors", "doors: [{index: 1, closed_at_start: true}, {index: 1, open_from_s: 5}]")) ==
          "x.yaml: key 'doors[1].index': door 1 already has an entry (doors[0])");
  }
  SECTION("door entry without effect") {
    CHECK(error_of(with("doors", "doors: [{index: 1}]")) ==
          "x.yaml: key 'doors[0]': does nothing (give closed_at_start: true, closed_from_s, open_from_s or "
          "close_within_m)");
  }
  SECTION("door negative time") {
    CHECK(error_of(with("doors", "doors: [{index: 1, closed_from_s: -1}]")) ==
          "x.yaml: key 'doors[0].closed_from_s': must be in [0, 1e+06] s, not -1");
  }
  SECTION("unknown fault kind") {
    CHECK(error_of(with("faults", "faults: [{kind: gremlins, from_s: 1}]")) ==
          "x.yaml: key 'faults[0].kind': unknown fault 'gremlins' (known: laser_dropout, frozen_scan, bad_ranges, "
          "odom_jump, wheel_slip, controller_stall, controller_kill, absurd_command, person_in_front, box_in_path, "
          "clock_jump, kidnap)");
  }
  SECTION("fault ending before it starts") {
    CHECK(error_of(with("faults", "faults: [{kind: frozen_scan, from_s: 5, to_s: 4}]")) ==
          "x.yaml: key 'faults[0].to_s': must be >= from_s (5), not 4");
  }
  SECTION("fault unknown key") {
    CHECK(error_of(with("faults", "faults: [{kind: frozen_scan, from_s: 5, until: 4}]")) ==
          "x.yaml: key 'faults[0].until': unknown key (allowed: kind, from_s, to_s, magnitude)");
  }
}

TEST_CASE("every fault kind is known by its name", "[scenario]") {
  const char* names[] = {"laser_dropout",   "frozen_scan",      "bad_ranges",      "odom_jump",
                         "wheel_slip",      "controller_stall", "controller_kill", "absurd_command",
                         "person_in_front", "box_in_path",      "clock_jump"};
  std::string faults = "faults:\n";
  for (const char* n : names) faults += std::string("  - {kind: ") + n + ", from_s: 1, to_s: 2, magnitude: 0.5}\n";
  const auto r = parse_scenario(with("faults", faults), "f.yaml", kScenarios, kMaps);
  INFO((r.ok() ? "" : r.error()));
  REQUIRE(r.ok());
  REQUIRE(r->faults.size() == 11);
  for (std::size_t i = 0; i < 11; ++i) CHECK(pp::scenario::fault_kind_name(r->faults[i].kind) == names[i]);
}

TEST_CASE("a map next to the scenario wins over maps_dir", "[scenario]") {
  const std::string dir = std::string(SCENARIO_TEST_DIR) + "/local_map";
  std::filesystem::create_directories(dir);
  // A local "hospital.json" that is just a 2 x 2 m room.
  write(dir + "/hospital.json", R"({"points": [{"x": 0, "y": 0}, {"x": 2, "y": 0}, {"x": 2, "y": 2}, {"x": 0, "y": 2}],
                                   "walls": [[0, 1], [1, 2], [2, 3], [3, 0]]})");
  write(dir + "/s.yaml", "map: hospital.json\nmission: drive\nstart: {x: 1, y: 1, theta: 0}\n");
  const auto r = pp::scenario::load_scenario(dir + "/s.yaml", kMaps);
  INFO((r.ok() ? "" : r.error()));
  REQUIRE(r.ok());
  CHECK(r->map_path == std::filesystem::weakly_canonical(dir + "/hospital.json").string());
  CHECK(r->source == dir + "/s.yaml");
  // Without the local file, the one in maps_dir is used.
  write(dir + "/t.yaml", "map: escape_room_1.json\nmission: drive\nstart: {x: 1, y: 1, theta: 0}\n");
  const auto t = pp::scenario::load_scenario(dir + "/t.yaml", kMaps);
  REQUIRE(t.ok());
  CHECK(t->map_path == std::filesystem::weakly_canonical(kMaps + "/escape_room_1.json").string());
  const auto missing = pp::scenario::load_scenario(dir + "/none.yaml", kMaps);
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error() == dir + "/none.yaml: cannot open the scenario file");
}

TEST_CASE("a generated escape room and its scenario read back exactly", "[scenario]") {
  const std::string dir = std::string(SCENARIO_TEST_DIR) + "/generated";
  std::filesystem::create_directories(dir);
  const auto room = pp::map::generate_escape_room(7);
  write(dir + "/room7.json", pp::map::to_json(room.map));
  write(dir + "/room7.yaml", pp::scenario::escape_scenario_yaml("room7.json", room.finish_line, room.start, 7));
  const auto r = pp::scenario::load_scenario(dir + "/room7.yaml", "");
  INFO((r.ok() ? "" : r.error()));
  REQUIRE(r.ok());
  CHECK(r->mission == Mission::escape);
  CHECK(r->start.x == room.start.x);
  CHECK(r->start.y == room.start.y);
  CHECK(r->start.theta == room.start.theta);
  REQUIRE(r->finish_line.has_value());
  CHECK(r->finish_line->a.x == room.finish_line.a.x);
  CHECK(r->finish_line->b.y == room.finish_line.b.y);
  CHECK(r->seed == 7);
  CHECK(r->time_limit_s == 300.0);
  CHECK(pp::scenario::mission_name(r->mission) == "escape");
}
