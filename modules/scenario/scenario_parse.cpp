// Reads a scenario file and checks every key against the map it names, so that a run never starts
// from a typo: the first problem is returned as "<file>: key '<key>': <what is wrong>".
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/input_file.hpp"
#include "core/robot.hpp"
#include "map/map.hpp"
#include "scenario/scenario.hpp"

namespace pp::scenario {
namespace {

namespace fs = std::filesystem;

// Thrown inside the parser only; parse_scenario turns it into an Error.
struct Invalid {
  std::string key;
  std::string message;
};

[[noreturn]] void invalid(const std::string& key, const std::string& message) { throw Invalid{key, message}; }

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "empty";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "undefined";
  }
}

std::string item(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }
std::string sub(const std::string& key, const std::string& name) { return key.empty() ? name : key + "." + name; }

void require_keys(const YAML::Node& n, const std::string& key, std::initializer_list<const char*> allowed) {
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok = ok || k == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok) invalid(sub(key, k), "unknown key (allowed: " + list + ")");
  }
}

YAML::Node mapping(const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) invalid(key, "must be a mapping {key: value, ...}, not " + kind_of(n));
  return n;
}

YAML::Node sequence(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence()) invalid(key, "must be a list, not " + kind_of(n));
  return n;
}

bool plain_scalar(const YAML::Node& n) { return n.IsScalar() && n.Tag() != "!"; }

double number(const YAML::Node& n, const std::string& key) {
  if (!plain_scalar(n))
    invalid(key, "must be a number, not " + (n.IsScalar() ? "the text \"" + n.Scalar() + "\"" : kind_of(n)));
  const std::string& s = n.Scalar();
  if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == ".inf" || s == "-.inf" || s == "+.inf" || s == ".Inf" ||
      s == "-.Inf" || s == ".INF" || s == "-.INF") {
    invalid(key, "must be finite, not " + s);
  }
  const bool digits_only = !s.empty() && s.find_first_not_of("0123456789+-.eE") == std::string::npos;
  char* end = nullptr;
  const double v = digits_only ? std::strtod(s.c_str(), &end) : 0.0;
  if (!digits_only || end != s.c_str() + s.size()) invalid(key, "must be a number, not '" + s + "'");
  if (!std::isfinite(v)) invalid(key, "must be finite, not " + s);
  return v;
}

long long integer(const YAML::Node& n, const std::string& key) {
  if (!plain_scalar(n)) invalid(key, "must be an integer, not " + kind_of(n));
  const std::string& s = n.Scalar();
  const std::size_t start = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (s.size() == start || s.find_first_not_of("0123456789", start) != std::string::npos || s.size() > 18) {
    invalid(key, "must be an integer, not '" + s + "'");
  }
  return std::stoll(s);
}

bool boolean(const YAML::Node& n, const std::string& key) {
  bool v = false;
  if (!plain_scalar(n) || !YAML::convert<bool>::decode(n, v)) invalid(key, "must be true or false, not " + kind_of(n));
  return v;
}

std::string text(const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) invalid(key, "must be text, not " + kind_of(n));
  return n.Scalar();
}

// A number in its physical range (scenario.hpp, Limits): (0, hi] when above_zero, else [lo, hi].
double ranged(const YAML::Node& n, const std::string& key, double lo, double hi, const char* unit,
              bool above_zero = false) {
  const double v = number(n, key);
  if ((above_zero ? v <= 0.0 : v < lo) || v > hi) {
    invalid(key, "must be in " + std::string(above_zero ? "(0" : "[" + fmt(lo)) + ", " + fmt(hi) + "]" +
                     (*unit ? std::string(" ") + unit : std::string()) + ", not " + fmt(v));
  }
  return v;
}

double time_s(const YAML::Node& n, const std::string& key) { return ranged(n, key, 0.0, kMaxTimeS, "s"); }
double size_m(const YAML::Node& n, const std::string& key) { return ranged(n, key, 0.0, kMaxObjectSizeM, "m", true); }
double speed(const YAML::Node& n, const std::string& key) { return ranged(n, key, 0.0, kMaxSpeedMps, "m/s", true); }
double distance_m(const YAML::Node& n, const std::string& key) { return ranged(n, key, 0.0, kMaxDistanceM, "m"); }
double angle(const YAML::Node& n, const std::string& key) { return ranged(n, key, -kMaxAngleRad, kMaxAngleRad, "rad"); }

// [x, y] (or [x, y, theta] when with_theta).
std::vector<double> tuple(const YAML::Node& n, const std::string& key, std::size_t size, const char* shape) {
  if (!n.IsSequence() || n.size() != size) {
    invalid(key, std::string("must be ") + shape + ", not " +
                     (n.IsSequence() ? "a list of " + std::to_string(n.size()) : kind_of(n)));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < size; ++i) out.push_back(number(n[i], item(key, i)));
  return out;
}

Vec2 point(const YAML::Node& n, const std::string& key) {
  const auto v = tuple(n, key, 2, "a point [x, y]");
  return {v[0], v[1]};
}

Pose2 pose_list(const YAML::Node& n, const std::string& key) {
  const auto v = tuple(n, key, 3, "a pose [x, y, theta]");
  angle(n[2], item(key, 2));
  return {v[0], v[1], v[2]};
}

// The first key given twice in a mapping, anywhere below n: yaml-cpp keeps both and n["key"]
// would silently take the first.
void refuse_duplicates(const YAML::Node& n, const std::string& key) {
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
      if (!seen.insert(k).second) {
        invalid(sub(key, k), "given twice (line " + std::to_string(it->first.Mark().line + 1) +
                                 "; a key may appear once in a mapping)");
      }
      refuse_duplicates(it->second, sub(key, k));
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) refuse_duplicates(n[i], item(key, i));
  }
}

bool intersect(const Segment& p, const Segment& q) {
  const double d1 = cross(p.b - p.a, q.a - p.a), d2 = cross(p.b - p.a, q.b - p.a);
  const double d3 = cross(q.b - q.a, p.a - q.a), d4 = cross(q.b - q.a, p.b - q.a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Crossing-number test of a point against a closed polygon.
bool inside_polygon(const map::Polygon& poly, Vec2 p) {
  bool in = false;
  for (const Segment& side : poly.sides) {
    if ((side.a.y > p.y) != (side.b.y > p.y)) {
      const double x = side.a.x + (p.y - side.a.y) / (side.b.y - side.a.y) * (side.b.x - side.a.x);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

// True when a segment touches the robot's footprint rectangle at pose.
bool footprint_hits(const Pose2& pose, const Segment& s) {
  const Pose2 inv = inverse(pose);
  const Vec2 a = transform(inv, s.a), b = transform(inv, s.b);
  auto inside = [](Vec2 p) {
    return p.x >= robot::kFootprintXMin && p.x <= robot::kFootprintXMax && p.y >= robot::kFootprintYMin &&
           p.y <= robot::kFootprintYMax;
  };
  if (inside(a) || inside(b)) return true;
  const Vec2 c[4] = {{robot::kFootprintXMax, robot::kFootprintYMax},
                     {robot::kFootprintXMin, robot::kFootprintYMax},
                     {robot::kFootprintXMin, robot::kFootprintYMin},
                     {robot::kFootprintXMax, robot::kFootprintYMin}};
  for (int k = 0; k < 4; ++k) {
    if (intersect({c[k], c[(k + 1) % 4]}, {a, b})) return true;
  }
  return false;
}

class Parser {
 public:
  Parser(std::string scenario_dir, std::string maps_dir)
      : scenario_dir_(std::move(scenario_dir)), maps_dir_(std::move(maps_dir)) {}

  Scenario run(const YAML::Node& root, const std::string& source) {
    Scenario s;
    s.source = source;
    if (!root.IsMap()) invalid("", "a scenario must be a mapping of keys, not " + kind_of(root));
    refuse_duplicates(root, "");
    require_keys(root, "",
                 {"map", "map_side", "mission", "cabinets", "start", "finish_line", "time_limit_s", "seed", "boxes",
                  "actors", "people", "doors", "faults"});
    if (!root["map"]) invalid("map", "missing (the map file, e.g. map: hospital.json)");
    load_map(root["map"], root["map_side"], s);
    if (!root["mission"]) invalid("mission", "missing (hospital, escape or drive)");
    const std::string mission = text(root["mission"], "mission");
    if (mission == "hospital") {
      s.mission = Mission::hospital;
    } else if (mission == "escape") {
      s.mission = Mission::escape;
    } else if (mission == "drive") {
      s.mission = Mission::drive;
    } else {
      invalid("mission", "must be hospital, escape or drive, not '" + mission + "'");
    }
    parse_cabinets(root["cabinets"], s);
    parse_start(root["start"], s);
    parse_finish(root["finish_line"], s);
    if (root["time_limit_s"]) s.time_limit_s = ranged(root["time_limit_s"], "time_limit_s", 0.0, kMaxTimeS, "s", true);
    if (root["seed"]) {
      const YAML::Node n = root["seed"];
      const auto seed = plain_scalar(n) ? parse_seed(n.Scalar()) : std::nullopt;
      if (!seed) invalid("seed", "must be an integer from 0 to 2^64-1, not " + kind_of(n));
      s.seed = *seed;
    }
    if (root["boxes"]) parse_boxes(root["boxes"], s);
    if (root["actors"]) parse_actors(root["actors"], s);
    if (root["people"]) parse_people(root["people"], s);
    if (root["doors"]) parse_doors(root["doors"], s);
    if (root["faults"]) parse_faults(root["faults"], s);
    return s;
  }

 private:
  // A file the scenario names (map, map_side): relative to the scenario's folder, then to maps/.
  std::string resolve(const YAML::Node& n, const std::string& key, std::string& resolved_out) const {
    const std::string name = text(n, key);
    if (name.empty()) invalid(key, "is empty");
    std::vector<fs::path> tried;
    fs::path found;
    if (fs::path(name).is_absolute()) {
      tried.push_back(name);
    } else {
      tried.push_back(fs::path(scenario_dir_.empty() ? "." : scenario_dir_) / name);
      if (!maps_dir_.empty()) tried.push_back(fs::path(maps_dir_) / name);
    }
    for (const fs::path& p : tried) {
      std::error_code ec;
      if (fs::is_regular_file(p, ec)) {
        found = p;
        break;
      }
    }
    if (found.empty()) {
      std::string where;
      for (const fs::path& p : tried) where += (where.empty() ? "" : ", ") + p.lexically_normal().string();
      invalid(key, "'" + name + "' not found (looked for " + where + ")");
    }
    std::error_code ec;
    fs::path resolved = fs::weakly_canonical(fs::absolute(found), ec);
    if (ec) resolved = fs::absolute(found).lexically_normal();
    resolved_out = resolved.string();
    return found.lexically_normal().string();
  }

  void load_map(const YAML::Node& n, const YAML::Node& side, Scenario& s) {
    const std::string found = resolve(n, "map", s.map_path);
    std::string side_found;
    if (side) side_found = resolve(side, "map_side", s.map_side_path);
    auto m = map::load_map(found, side_found);
    if (!m.ok()) invalid(side && m.error().rfind(side_found, 0) == 0 ? "map_side" : "map", m.error());
    map_ = std::move(*m);
  }

  void inside_map(Vec2 p, const std::string& key) const {
    const map::Bounds& b = map_.bounds;
    if (p.x < b.min_x || p.x > b.max_x || p.y < b.min_y || p.y > b.max_y) {
      invalid(key, "(" + fmt(p.x) + ", " + fmt(p.y) + ") is outside the map (x " + fmt(b.min_x) + ".." + fmt(b.max_x) +
                       ", y " + fmt(b.min_y) + ".." + fmt(b.max_y) + ")");
    }
  }

  void parse_cabinets(const YAML::Node& n, Scenario& s) {
    if (s.mission != Mission::hospital) {
      if (n) invalid("cabinets", "only for mission hospital");
      return;
    }
    if (!n) invalid("cabinets", "missing (the visit order, e.g. cabinets: [0, 3, 1])");
    sequence(n, "cabinets");
    if (n.size() == 0) invalid("cabinets", "is empty (give the visit order, e.g. [0, 3, 1])");
    const long long count = static_cast<long long>(map_.cabinets.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
      const long long c = integer(n[i], item("cabinets", i));
      if (c < 0 || c >= count) {
        invalid(item("cabinets", i), "cabinet " + std::to_string(c) + " does not exist (map has " +
                                         (count ? "0.." + std::to_string(count - 1) : std::string("none")) + ")");
      }
      s.cabinets.push_back(static_cast<int>(c));
    }
  }

  void parse_start(const YAML::Node& n, Scenario& s) {
    if (!n || (n.IsScalar() && n.Scalar() == "random")) {
      if (!map_.start_area) {
        invalid("start", std::string(n ? "'random'" : "missing, so 'random',") + " needs a start_area in the map (" +
                             map_.source + " has none); give start: {x: .., y: .., theta: ..}");
      }
      s.random_start = true;
      return;
    }
    if (!n.IsMap()) invalid("start", "must be {x: .., y: .., theta: ..} or random, not " + kind_of(n));
    require_keys(n, "start", {"x", "y", "theta"});
    for (const char* k : {"x", "y", "theta"}) {
      if (!n[k]) invalid(sub("start", k), "missing");
    }
    s.start = {number(n["x"], "start.x"), number(n["y"], "start.y"), angle(n["theta"], "start.theta")};
    inside_map(position(s.start), "start");
    for (const Segment& w : map::static_segments(map_)) {
      if (footprint_hits(s.start, w)) {
        invalid("start", "the robot at (" + fmt(s.start.x) + ", " + fmt(s.start.y) + ", " + fmt(s.start.theta) +
                             ") overlaps a wall or cabinet (from (" + fmt(w.a.x) + ", " + fmt(w.a.y) + ") to (" +
                             fmt(w.b.x) + ", " + fmt(w.b.y) + "))");
      }
    }
    on_floor(s.start);
  }

  // The start must be on the floor: not inside a cabinet, and inside the walls. "Inside" is told by
  // rays: from outside a room (even inside its bounding box) more than a quarter of all directions
  // leave the map without meeting a wall (half beside a straight wall, 28 % in an outer corner of
  // the escape rooms), from inside only those through an open exit do (a few percent seen from the
  // room, up to a quarter at the far end of the escape corridor).
  void on_floor(const Pose2& start) const {
    const Vec2 p = position(start);
    const std::string at = "the robot at (" + fmt(start.x) + ", " + fmt(start.y) + ")";
    for (const map::Cabinet& c : map_.cabinets) {
      if (inside_polygon(c.shape, p)) invalid("start", at + " is inside cabinet " + std::to_string(c.index));
    }
    const std::vector<Segment> statics = map::static_segments(map_);
    const map::Bounds& b = map_.bounds;
    const double reach = 2.0 * (b.max_x - b.min_x + b.max_y - b.min_y) + 1.0;
    constexpr int kRays = 36;
    int escaping = 0;
    for (int k = 0; k < kRays; ++k) {
      const double a = 2.0 * 3.14159265358979323846 * k / kRays;
      const Segment ray{p, {p.x + reach * std::cos(a), p.y + reach * std::sin(a)}};
      bool met = false;
      for (const Segment& w : statics) met = met || intersect(ray, w);
      if (!met) ++escaping;
    }
    if (4 * escaping > kRays) {
      invalid("start", at + " is not inside the walls of " + map_.source + " (" + std::to_string(escaping) + " of " +
                           std::to_string(kRays) + " directions from it meet no wall)");
    }
  }

  void parse_finish(const YAML::Node& n, Scenario& s) {
    if (s.mission != Mission::escape) {
      if (n) invalid("finish_line", "only for mission escape");
      return;
    }
    if (!n) invalid("finish_line", "missing (mission escape needs finish_line: [[x0, y0], [x1, y1]])");
    if (!n.IsSequence() || n.size() != 2) {
      invalid("finish_line", "must be [[x0, y0], [x1, y1]], not " +
                                 (n.IsSequence() ? "a list of " + std::to_string(n.size()) : kind_of(n)));
    }
    const Segment f{point(n[0], "finish_line[0]"), point(n[1], "finish_line[1]")};
    if (length(f) < 1e-6) invalid("finish_line", "has zero length");
    s.finish_line = f;
  }

  void parse_boxes(const YAML::Node& list, Scenario& s) {
    sequence(list, "boxes");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = item("boxes", i);
      const YAML::Node n = mapping(list[i], key);
      require_keys(n, key, {"x", "y", "theta", "length", "width"});
      Box b;
      for (const char* k : {"x", "y"}) {
        if (!n[k]) invalid(sub(key, k), "missing");
      }
      b.pose = {number(n["x"], sub(key, "x")), number(n["y"], sub(key, "y")),
                n["theta"] ? angle(n["theta"], sub(key, "theta")) : 0.0};
      if (n["length"]) b.length = size_m(n["length"], sub(key, "length"));
      if (n["width"]) b.width = size_m(n["width"], sub(key, "width"));
      inside_map(position(b.pose), key);
      s.boxes.push_back(b);
    }
  }

  void parse_actors(const YAML::Node& list, Scenario& s) {
    sequence(list, "actors");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = item("actors", i);
      const YAML::Node n = mapping(list[i], key);
      require_keys(n, key, {"length", "width", "velocity", "trigger_radius", "repeat", "init_pose", "final_pose"});
      Actor a;
      if (n["length"]) a.length = size_m(n["length"], sub(key, "length"));
      if (n["width"]) a.width = size_m(n["width"], sub(key, "width"));
      if (n["velocity"]) a.velocity = speed(n["velocity"], sub(key, "velocity"));
      if (n["trigger_radius"]) a.trigger_radius = distance_m(n["trigger_radius"], sub(key, "trigger_radius"));
      if (n["repeat"]) a.repeat = boolean(n["repeat"], sub(key, "repeat"));
      for (const char* k : {"init_pose", "final_pose"}) {
        if (!n[k]) invalid(sub(key, k), "missing ([x, y, theta])");
      }
      a.init_pose = pose_list(n["init_pose"], sub(key, "init_pose"));
      a.final_pose = pose_list(n["final_pose"], sub(key, "final_pose"));
      inside_map(position(a.init_pose), sub(key, "init_pose"));
      inside_map(position(a.final_pose), sub(key, "final_pose"));
      s.actors.push_back(a);
    }
  }

  void parse_people(const YAML::Node& list, Scenario& s) {
    sequence(list, "people");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = item("people", i);
      const YAML::Node n = mapping(list[i], key);
      require_keys(n, key, {"radius", "velocity", "start_s", "waypoints"});
      Person p;
      if (n["radius"]) p.radius = ranged(n["radius"], sub(key, "radius"), 0.0, kMaxPersonRadiusM, "m", true);
      if (n["velocity"]) p.velocity = speed(n["velocity"], sub(key, "velocity"));
      if (n["start_s"]) p.start_s = time_s(n["start_s"], sub(key, "start_s"));
      if (!n["waypoints"]) invalid(sub(key, "waypoints"), "missing ([[x, y], ...])");
      const std::string wkey = sub(key, "waypoints");
      sequence(n["waypoints"], wkey);
      if (n["waypoints"].size() == 0) invalid(wkey, "is empty");
      for (std::size_t k = 0; k < n["waypoints"].size(); ++k) {
        p.waypoints.push_back(point(n["waypoints"][k], item(wkey, k)));
        inside_map(p.waypoints.back(), item(wkey, k));
      }
      s.people.push_back(p);
    }
  }

  void parse_doors(const YAML::Node& list, Scenario& s) {
    sequence(list, "doors");
    const long long count = static_cast<long long>(map_.doors.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = item("doors", i);
      const YAML::Node n = mapping(list[i], key);
      require_keys(n, key, {"index", "closed_from_s", "open_from_s", "closed_at_start", "close_within_m"});
      if (!n["index"]) invalid(sub(key, "index"), "missing (the map's door number)");
      DoorEvent d;
      const long long index = integer(n["index"], sub(key, "index"));
      if (index < 0 || index >= count) {
        invalid(sub(key, "index"), "door " + std::to_string(index) + " does not exist (map has " +
                                       (count ? "0.." + std::to_string(count - 1) : std::string("none")) + ")");
      }
      d.index = static_cast<int>(index);
      for (std::size_t k = 0; k < s.doors.size(); ++k) {
        if (s.doors[k].index == d.index) {
          invalid(sub(key, "index"),
                  "door " + std::to_string(index) + " already has an entry (" + item("doors", k) + ")");
        }
      }
      if (n["closed_from_s"]) d.closed_from_s = time_s(n["closed_from_s"], sub(key, "closed_from_s"));
      if (n["open_from_s"]) d.open_from_s = time_s(n["open_from_s"], sub(key, "open_from_s"));
      if (n["closed_at_start"]) d.closed_at_start = boolean(n["closed_at_start"], sub(key, "closed_at_start"));
      if (n["close_within_m"]) d.close_within_m = distance_m(n["close_within_m"], sub(key, "close_within_m"));
      if (!d.closed_from_s && !d.open_from_s && !d.closed_at_start && !d.close_within_m) {
        invalid(key, "does nothing (give closed_at_start: true, closed_from_s, open_from_s or close_within_m)");
      }
      if (d.closed_from_s && d.open_from_s && *d.closed_from_s == *d.open_from_s) {
        invalid(key, "closed_from_s and open_from_s are both " + fmt(*d.closed_from_s));
      }
      s.doors.push_back(d);
    }
  }

  void parse_faults(const YAML::Node& list, Scenario& s) {
    static const std::pair<const char*, FaultKind> kKinds[] = {
        {"laser_dropout", FaultKind::laser_dropout},     {"frozen_scan", FaultKind::frozen_scan},
        {"bad_ranges", FaultKind::bad_ranges},           {"odom_jump", FaultKind::odom_jump},
        {"wheel_slip", FaultKind::wheel_slip},           {"controller_stall", FaultKind::controller_stall},
        {"controller_kill", FaultKind::controller_kill}, {"absurd_command", FaultKind::absurd_command},
        {"person_in_front", FaultKind::person_in_front}, {"box_in_path", FaultKind::box_in_path},
        {"clock_jump", FaultKind::clock_jump},           {"kidnap", FaultKind::kidnap},
    };
    sequence(list, "faults");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = item("faults", i);
      const YAML::Node n = mapping(list[i], key);
      require_keys(n, key, {"kind", "from_s", "to_s", "magnitude"});
      if (!n["kind"]) invalid(sub(key, "kind"), "missing");
      const std::string kind = text(n["kind"], sub(key, "kind"));
      Fault f;
      bool known = false;
      std::string names;
      for (const auto& [name, value] : kKinds) {
        names += (names.empty() ? "" : ", ") + std::string(name);
        if (kind == name) {
          f.kind = value;
          known = true;
        }
      }
      if (!known) invalid(sub(key, "kind"), "unknown fault '" + kind + "' (known: " + names + ")");
      if (!n["from_s"]) invalid(sub(key, "from_s"), "missing");
      f.from_s = time_s(n["from_s"], sub(key, "from_s"));
      f.to_s = n["to_s"] ? time_s(n["to_s"], sub(key, "to_s")) : f.from_s;
      if (f.to_s < f.from_s) invalid(sub(key, "to_s"), "must be >= from_s (" + fmt(f.from_s) + "), not " + fmt(f.to_s));
      if (n["magnitude"])
        f.magnitude = ranged(n["magnitude"], sub(key, "magnitude"), -kMaxMagnitude, kMaxMagnitude, "");
      s.faults.push_back(f);
    }
  }

  std::string scenario_dir_;
  std::string maps_dir_;
  map::Map map_;
};

}  // namespace

std::optional<uint64_t> parse_seed(const std::string& v) {
  if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 20 ||
      (v.size() == 20 && v > "18446744073709551615")) {
    return std::nullopt;
  }
  return std::stoull(v);
}

std::string mission_name(Mission m) {
  switch (m) {
    case Mission::hospital:
      return "hospital";
    case Mission::escape:
      return "escape";
    case Mission::drive:
      return "drive";
  }
  return "?";
}

Result<Scenario> parse_scenario(const std::string& yaml_text, const std::string& source,
                                const std::string& scenario_dir, const std::string& maps_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return Error{source + ": line " + std::to_string(e.mark.line + 1) + ", column " +
                 std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg};
  }
  try {
    return Parser(scenario_dir, maps_dir).run(root, source);
  } catch (const Invalid& e) {
    if (e.key.empty()) return Error{source + ": " + e.message};
    return Error{source + ": key '" + e.key + "': " + e.message};
  } catch (const YAML::Exception& e) {
    return Error{source + ": " + e.what()};
  }
}

Result<Scenario> load_scenario(const std::string& path, const std::string& maps_dir) {
  if (auto bad = check_input_file(path, "the scenario file")) return *bad;
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the scenario file"};
  std::ostringstream text;
  text << in.rdbuf();
  const std::string dir = fs::path(path).parent_path().string();
  return parse_scenario(text.str(), path, dir.empty() ? "." : dir, maps_dir);
}

}  // namespace pp::scenario
