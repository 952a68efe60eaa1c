// Wall loops to maps (see wall_loop.hpp).
#include "map/wall_loop.hpp"

#include <algorithm>
#include <cmath>

namespace pp::map {
namespace {

bool same(Vec2 a, Vec2 b) { return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9; }

}  // namespace

std::vector<Vec2> clean_loop(const std::vector<Vec2>& loop) {
  std::vector<Vec2> pts;
  for (const Vec2& p : loop) {
    if (pts.empty() || !same(pts.back(), p)) pts.push_back(p);
  }
  while (pts.size() > 1 && same(pts.front(), pts.back())) pts.pop_back();
  bool changed = true;
  while (changed && pts.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec2 prev = pts[(i + pts.size() - 1) % pts.size()], next = pts[(i + 1) % pts.size()];
      const Vec2 in = pts[i] - prev, out = next - pts[i];
      if (std::abs(cross(in, out)) < 1e-12 && dot(in, out) > 0.0) {
        pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  return pts;
}

Map map_from_loop(const std::vector<Vec2>& loop, const std::string& source) {
  const std::vector<Vec2> pts = clean_loop(loop);
  Map map;
  map.source = source;
  map.points = pts;
  for (std::size_t i = 0; i < pts.size(); ++i) map.walls.push_back({pts[i], pts[(i + 1) % pts.size()]});
  Bounds& bounds = map.bounds;
  bounds = {pts[0].x, pts[0].y, pts[0].x, pts[0].y};
  for (const Vec2& p : pts) {
    bounds.min_x = std::min(bounds.min_x, p.x);
    bounds.min_y = std::min(bounds.min_y, p.y);
    bounds.max_x = std::max(bounds.max_x, p.x);
    bounds.max_y = std::max(bounds.max_y, p.y);
  }
  return map;
}

}  // namespace pp::map
