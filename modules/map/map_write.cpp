// Writes a Map back in the course's JSON format, one point or segment per line so that a generated
// map stays readable and diffable. Numbers use the shortest text that reads back to the same double.
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "map/map.hpp"

namespace pp::map {
namespace {

class PointTable {
 public:
  int index_of(Vec2 p) {
    const auto key = std::make_pair(p.x, p.y);
    const auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const int i = static_cast<int>(points_.size());
    index_.emplace(key, i);
    points_.push_back(p);
    return i;
  }
  const std::vector<Vec2>& points() const { return points_; }

 private:
  std::map<std::pair<double, double>, int> index_;
  std::vector<Vec2> points_;
};

std::string number(double v) { return nlohmann::json(v).dump(); }

std::string pair_text(PointTable& table, const Segment& s) {
  return "[" + std::to_string(table.index_of(s.a)) + ", " + std::to_string(table.index_of(s.b)) + "]";
}

std::string polygon_text(PointTable& table, const Polygon& p) {
  std::string out = "[";
  for (std::size_t i = 0; i < p.sides.size(); ++i) out += (i ? ", " : "") + pair_text(table, p.sides[i]);
  return out + "]";
}

std::string list_text(const std::vector<std::string>& items, const char* indent) {
  if (items.empty()) return "[]";
  std::string out = "[\n";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += indent + items[i] + (i + 1 < items.size() ? ",\n" : "\n");
  }
  return out + "  ]";
}

}  // namespace

std::string to_json(const Map& map) {
  PointTable table;
  // Walls first so that their points come first, as in the course's files.
  std::vector<std::string> walls, cabinets, doors;
  for (const Segment& s : map.walls) walls.push_back(pair_text(table, s));
  for (const Cabinet& c : map.cabinets) cabinets.push_back(polygon_text(table, c.shape));
  for (const Polygon& d : map.doors) doors.push_back(polygon_text(table, d));
  std::string start_area;
  if (map.start_area) start_area = polygon_text(table, *map.start_area);
  std::vector<std::string> points;
  for (const Vec2& p : table.points()) points.push_back("{\"x\": " + number(p.x) + ", \"y\": " + number(p.y) + "}");

  std::string out = "{\n";
  out += "  \"points\": " + list_text(points, "    ") + ",\n";
  out += "  \"walls\": " + list_text(walls, "    ") + ",\n";
  out += "  \"cabinets\": " + list_text(cabinets, "    ");
  if (!map.doors.empty()) out += ",\n  \"doors\": " + list_text(doors, "    ");
  if (map.start_area) out += ",\n  \"start_area\": " + start_area;
  return out + "\n}\n";
}

}  // namespace pp::map
