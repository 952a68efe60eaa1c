// The side file of a grid map: what an occupancy image cannot say (which blob is cabinet 3 and
// where its front is, where the doors and the start area are), checked against the image so that a
// cabinet that is not drawn, a door drawn as wall or a start area off the map is refused at load.
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "core/input_file.hpp"
#include "map/grid_map.hpp"
#include "map/yaml_fields.hpp"

namespace pp::map {
namespace {

using detail::fmt;
using detail::YamlFailure;

std::string at(Vec2 p) { return "(" + fmt(p.x) + ", " + fmt(p.y) + ")"; }

Vec2 mean_corner(const Polygon& p) {
  Vec2 c{};
  for (const Segment& s : p.sides) c = c + s.a;
  return (1.0 / static_cast<double>(p.sides.size())) * c;
}

class SideParser {
 public:
  SideParser(std::string path, Map& map) : path_(std::move(path)), map_(map) {}

  void run(const YAML::Node& root) {
    if (root.IsNull()) return;  // an empty side file: no cabinets, doors or start area
    if (!root.IsMap()) throw YamlFailure{path_ + ": a side file must be a YAML mapping (cabinets, doors, start_area)"};
    for (const auto& kv : root) {
      const std::string k = kv.first.as<std::string>();
      if (k != "cabinets" && k != "doors" && k != "start_area")
        fail(k, "unknown key (a side file has cabinets, doors, start_area)");
    }
    const auto list = [&](const char* key) {
      const YAML::Node n = root[key];
      if (n && !n.IsSequence()) fail(key, "must be a list of {corners: [[x, y], ...]}");
      return n;
    };
    if (const YAML::Node cabs = list("cabinets")) {
      for (std::size_t i = 0; i < cabs.size(); ++i) {
        const std::string key = "cabinets[" + std::to_string(i) + "]";
        const Polygon p = polygon(corners_of(cabs[i], key), key + ".corners");
        const Vec2 c = mean_corner(p);
        if (map_.grid->state_at(c) != CellState::occupied)
          fail(key, "is not drawn in the image: its centre " + at(c) +
                        " is not an occupied cell (the image holds the cabinet, the side file only names it)");
        map_.cabinets.push_back(make_cabinet(static_cast<int>(i), p));
      }
    }
    if (const YAML::Node doors = list("doors")) {
      for (std::size_t i = 0; i < doors.size(); ++i) {
        const std::string key = "doors[" + std::to_string(i) + "]";
        const Polygon p = polygon(corners_of(doors[i], key), key + ".corners");
        const Vec2 c = mean_corner(p);
        if (map_.grid->state_at(c) == CellState::occupied)
          fail(key,
               "its centre " + at(c) + " is an occupied cell: draw the doorway free, the simulator closes the door");
        map_.doors.push_back(p);
      }
    }
    if (const YAML::Node s = root["start_area"]) {
      const Polygon p = polygon(s, "start_area");
      const Vec2 c = mean_corner(p);
      if (map_.grid->state_at(c) != CellState::free)
        fail("start_area", "its centre " + at(c) + " is not a free cell of the image");
      map_.start_area = p;
    }
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    detail::yaml_fail(path_, key, message);
  }

  YAML::Node corners_of(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap() || !n["corners"]) fail(key, "must be {corners: [[x, y], ...]}");
    for (const auto& kv : n)
      if (kv.first.as<std::string>() != "corners")
        fail(key + "." + kv.first.as<std::string>(), "unknown key (only corners)");
    return n["corners"];
  }

  double number(const YAML::Node& n, const std::string& key) const { return detail::yaml_number(n, path_, key); }

  // Corners on the map (inside the image), at least 3, no side of zero length, non-zero area.
  Polygon polygon(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() < 3) fail(key, "must be a list of at least 3 corners [x, y]");
    const Bounds& b = map_.bounds;
    std::vector<Vec2> pts;
    for (std::size_t k = 0; k < n.size(); ++k) {
      const std::string sub = key + "[" + std::to_string(k) + "]";
      if (!n[k].IsSequence() || n[k].size() != 2) fail(sub, "must be a corner [x, y]");
      const Vec2 p{number(n[k][0], sub + "[0]"), number(n[k][1], sub + "[1]")};
      if (p.x < b.min_x || p.x > b.max_x || p.y < b.min_y || p.y > b.max_y)
        fail(sub, at(p) + " is off the map (the image covers x " + fmt(b.min_x) + ".." + fmt(b.max_x) + ", y " +
                      fmt(b.min_y) + ".." + fmt(b.max_y) + ")");
      pts.push_back(p);
    }
    Polygon poly;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Segment s{pts[k], pts[(k + 1) % pts.size()]};
      if (length(s) < 1e-9)
        fail(key + "[" + std::to_string((k + 1) % pts.size()) + "]",
             "repeats the previous corner (a zero-length side)");
      poly.sides.push_back(s);
    }
    if (std::abs(signed_area(poly)) < 1e-9) fail(key, "polygon has zero area");
    return poly;
  }

  std::string path_;
  Map& map_;
};

}  // namespace

Result<bool> apply_side_file(Map& map, const std::string& side_path) {
  if (!map.grid) return Error{side_path + ": a side file belongs to a grid map, and " + map.source + " is not one"};
  if (auto bad = check_input_file(side_path, "the side file")) return *bad;
  try {
    SideParser(side_path, map).run(YAML::LoadFile(side_path));
  } catch (const YamlFailure& f) {
    return Error{f.message};
  } catch (const YAML::BadFile&) {
    return Error{side_path + ": cannot open the side file"};
  } catch (const YAML::Exception& e) {
    return Error{side_path + ": not valid YAML: " + e.what()};
  }
  return true;
}

}  // namespace pp::map
