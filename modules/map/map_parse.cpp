// Loads the course's JSON map format and validates every part of it, so that no module ever sees a
// half-valid map: the first problem found is returned as one message naming the key and index.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/input_file.hpp"
#include "map/grid_map.hpp"
#include "map/map.hpp"

namespace pp::map {
namespace {

using nlohmann::json;

constexpr double kSamePointTolerance = 1e-9;  // m: two indices at the same place chain together
constexpr double kMinArea = 1e-9;             // m^2

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string at(Vec2 p) { return "(" + fmt(p.x) + ", " + fmt(p.y) + ")"; }

Error fail(const std::string& source, const std::string& key, const std::string& message) {
  return Error{source + ": key '" + key + "': " + message};
}

std::string type_name(const json& j) { return j.type_name(); }

// A segment as two point indices, validated against the point list.
struct IndexPair {
  int a = 0;
  int b = 0;
};

class Parser {
 public:
  Parser(const json& root, std::string source) : root_(root), source_(std::move(source)) {}

  Result<Map> run() {
    if (!root_.is_object()) {
      return Error{source_ + ": a map must be a JSON object, not " + type_name(root_)};
    }
    for (const auto& item : root_.items()) {
      const std::string& k = item.key();
      if (k != "points" && k != "walls" && k != "cabinets" && k != "doors" && k != "start_area") {
        return fail(source_, k, "unknown key (a map has points, walls, cabinets, doors, start_area)");
      }
    }
    Map map;
    map.source = source_;
    if (auto e = parse_points(map)) return *e;
    if (auto e = parse_walls(map)) return *e;
    if (root_.contains("cabinets")) {
      const json& list = root_["cabinets"];
      if (!list.is_array()) return fail(source_, "cabinets", "must be an array of polygons, not " + type_name(list));
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string key = "cabinets[" + std::to_string(i) + "]";
        Polygon shape;
        if (auto e = parse_polygon(list[i], key, map.points, shape)) return *e;
        map.cabinets.push_back(make_cabinet(static_cast<int>(i), shape));
      }
    }
    if (root_.contains("doors")) {
      const json& list = root_["doors"];
      if (!list.is_array()) return fail(source_, "doors", "must be an array of polygons, not " + type_name(list));
      for (std::size_t i = 0; i < list.size(); ++i) {
        Polygon shape;
        if (auto e = parse_polygon(list[i], "doors[" + std::to_string(i) + "]", map.points, shape)) return *e;
        map.doors.push_back(shape);
      }
    }
    if (root_.contains("start_area")) {
      Polygon shape;
      if (auto e = parse_polygon(root_["start_area"], "start_area", map.points, shape)) return *e;
      map.start_area = shape;
    }
    return map;
  }

 private:
  std::optional<Error> parse_points(Map& map) {
    if (!root_.contains("points")) return fail(source_, "points", "missing (a map needs points and walls)");
    const json& list = root_["points"];
    if (!list.is_array())
      return fail(source_, "points", "must be an array of {\"x\": .., \"y\": ..}, not " + type_name(list));
    if (list.empty()) return fail(source_, "points", "is empty");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = "points[" + std::to_string(i) + "]";
      const json& p = list[i];
      if (!p.is_object()) return fail(source_, key, "must be an object {\"x\": .., \"y\": ..}, not " + type_name(p));
      for (const auto& item : p.items()) {
        if (item.key() != "x" && item.key() != "y" && item.key() != "_comment") {
          return fail(source_, key + "." + item.key(), "unknown key (a point has x, y and an optional _comment)");
        }
      }
      Vec2 v;
      for (const char* axis : {"x", "y"}) {
        if (!p.contains(axis)) return fail(source_, key + "." + axis, "missing");
        const json& c = p[axis];
        if (!c.is_number()) return fail(source_, key + "." + axis, "must be a number, not " + type_name(c));
        const double d = c.get<double>();
        if (!std::isfinite(d)) return fail(source_, key + "." + axis, "must be finite, not " + fmt(d));
        if (std::abs(d) > kMaxMapCoordinate) {
          return fail(source_, key + "." + axis,
                      fmt(d) + " is outside the map extent (|" + axis + "| <= " + fmt(kMaxMapCoordinate) + " m)");
        }
        (axis[0] == 'x' ? v.x : v.y) = d;
      }
      map.points.push_back(v);
    }
    Bounds& b = map.bounds;
    b = {map.points[0].x, map.points[0].y, map.points[0].x, map.points[0].y};
    for (const Vec2& p : map.points) {
      b.min_x = std::min(b.min_x, p.x);
      b.min_y = std::min(b.min_y, p.y);
      b.max_x = std::max(b.max_x, p.x);
      b.max_y = std::max(b.max_y, p.y);
    }
    return std::nullopt;
  }

  std::optional<Error> parse_walls(Map& map) {
    if (!root_.contains("walls")) return fail(source_, "walls", "missing (a map needs points and walls)");
    const json& list = root_["walls"];
    if (!list.is_array())
      return fail(source_, "walls", "must be an array of [a, b] point index pairs, not " + type_name(list));
    for (std::size_t i = 0; i < list.size(); ++i) {
      IndexPair pair;
      if (auto e = parse_pair(list[i], "walls[" + std::to_string(i) + "]", map.points, pair)) return *e;
      map.walls.push_back({map.points[pair.a], map.points[pair.b]});
    }
    return std::nullopt;
  }

  std::optional<Error> parse_pair(const json& s, const std::string& key, const std::vector<Vec2>& points,
                                  IndexPair& out) {
    if (!s.is_array() || s.size() != 2) {
      return fail(source_, key,
                  "must be a pair [a, b] of point indices, not " +
                      (s.is_array() ? "an array of " + std::to_string(s.size()) : type_name(s)));
    }
    int idx[2];
    for (int k = 0; k < 2; ++k) {
      const std::string sub = key + "[" + std::to_string(k) + "]";
      const json& v = s[static_cast<std::size_t>(k)];
      if (!v.is_number_integer()) {
        return fail(source_, sub,
                    "must be an integer point index, not " + (v.is_number() ? "the number " + v.dump() : type_name(v)));
      }
      // Compared unsigned first: a huge unsigned index would wrap in a signed read.
      const bool too_big = v.is_number_unsigned() && v.get<unsigned long long>() >= points.size();
      const long long n = too_big ? -1 : v.get<long long>();
      if (too_big || n < 0 || n >= static_cast<long long>(points.size())) {
        return fail(source_, sub,
                    "point " + v.dump() + " does not exist (points has 0.." + std::to_string(points.size() - 1) + ")");
      }
      idx[k] = static_cast<int>(n);
    }
    if (norm(points[idx[1]] - points[idx[0]]) < kSamePointTolerance) {
      return fail(source_, key,
                  "zero-length segment (points " + std::to_string(idx[0]) + " and " + std::to_string(idx[1]) +
                      " are both at " + at(points[idx[0]]) + ")");
    }
    out = {idx[0], idx[1]};
    return std::nullopt;
  }

  // A closed polygon of chained segments; each pair may be written in either direction.
  std::optional<Error> parse_polygon(const json& list, const std::string& key, const std::vector<Vec2>& points,
                                     Polygon& out) {
    if (!list.is_array()) return fail(source_, key, "must be an array of [a, b] segments, not " + type_name(list));
    if (list.size() < 3) {
      return fail(source_, key, "a closed polygon needs at least 3 segments, has " + std::to_string(list.size()));
    }
    std::vector<IndexPair> pairs(list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (auto e = parse_pair(list[i], key + "[" + std::to_string(i) + "]", points, pairs[i])) return *e;
    }
    auto same = [&](int p, int q) { return p == q || norm(points[p] - points[q]) < kSamePointTolerance; };
    // The first side's direction is whichever lets it reach the second side.
    if (!same(pairs[0].b, pairs[1].a) && !same(pairs[0].b, pairs[1].b)) {
      if (same(pairs[0].a, pairs[1].a) || same(pairs[0].a, pairs[1].b)) {
        std::swap(pairs[0].a, pairs[0].b);
      } else {
        return fail(source_, key + "[1]",
                    "does not touch " + key +
                        "[0]: a polygon's segments must chain, "
                        "each starting where the previous one ends");
      }
    }
    for (std::size_t i = 1; i < pairs.size(); ++i) {
      const int end = pairs[i - 1].b;
      if (same(end, pairs[i].b) && !same(end, pairs[i].a)) std::swap(pairs[i].a, pairs[i].b);
      if (!same(end, pairs[i].a)) {
        return fail(source_, key + "[" + std::to_string(i) + "]",
                    "does not start where " + key + "[" + std::to_string(i - 1) + "] ends (point " +
                        std::to_string(end) + " at " + at(points[end]) + "): a polygon's segments must chain");
      }
    }
    if (!same(pairs.back().b, pairs.front().a)) {
      return fail(source_, key,
                  "polygon not closed: the last segment ends at point " + std::to_string(pairs.back().b) + " " +
                      at(points[pairs.back().b]) + ", the first starts at point " + std::to_string(pairs.front().a) +
                      " " + at(points[pairs.front().a]));
    }
    out.sides.clear();
    for (const IndexPair& p : pairs) out.sides.push_back({points[p.a], points[p.b]});
    if (std::abs(signed_area(out)) < kMinArea) return fail(source_, key, "polygon has zero area");
    return std::nullopt;
  }

  const json& root_;
  std::string source_;
};

// Finds the first key given twice in one object while nlohmann parses (its DOM keeps the last
// one silently), with the path of the object it is in, e.g. "points[3].x".
class DuplicateKeys {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        frames_.push_back({event == json::parse_event_t::array_start, 0, {}, {}});
        break;
      case json::parse_event_t::key:
        if (!frames_.empty()) {
          Frame& f = frames_.back();
          f.key = parsed.get<std::string>();
          if (!f.keys.insert(f.key).second && !first_) first_ = path();
        }
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        next_element();
        break;
      case json::parse_event_t::value:
        next_element();
        break;
    }
    return true;
  }
  const std::optional<std::string>& first() const { return first_; }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;  // of the element being read, in an array
    std::string key;        // being read, in an object
    std::set<std::string> keys;
  };
  // Built only for the message: a path per frame would grow with the square of the depth.
  std::string path() const {
    std::string out;
    for (const Frame& f : frames_) {
      out += f.array ? "[" + std::to_string(f.index) + "]" : (out.empty() ? f.key : "." + f.key);
    }
    return out;
  }
  void next_element() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::vector<Frame> frames_;
  std::optional<std::string> first_;
};

}  // namespace

Result<Map> parse_map(const std::string& json_text, const std::string& source) {
  json root;
  DuplicateKeys duplicates;
  try {
    root = json::parse(json_text, std::ref(duplicates));
  } catch (const json::exception& e) {
    return Error{source + ": not valid JSON: " + e.what()};
  }
  if (duplicates.first()) {
    return fail(source, *duplicates.first(), "given twice (a key may appear once in an object)");
  }
  return Parser(root, source).run();
}

Result<Map> load_map(const std::string& path, const std::string& side_path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") return load_grid_map(path, side_path);
  if (!side_path.empty())
    return Error{side_path + ": a side file belongs to a grid map (map_server YAML), and " + path + " is a JSON map"};
  if (auto bad = check_input_file(path, "the map file")) return *bad;
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the map file"};
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error{path + ": cannot read the map file"};
  return parse_map(text.str(), path);
}

}  // namespace pp::map
