// A course JSON map drawn as an occupancy grid (`picopilot map convert`). The JSON gives walls as
// outlines, so which side of a line is solid follows from where the robot can go: the cells whose
// centres the start area reaches without crossing a line are free, those outside the building are
// unknown, and everything enclosed (wall bodies, cabinets) is occupied. Cells are classified by
// their centres, so a face is moved to the nearest cell edge (on it when it is a multiple of the
// resolution, as in the hospital).
#include <algorithm>
#include <cmath>
#include <deque>

#include "map/grid_map.hpp"

namespace pp::map {
namespace {

// Room around the map's points so that the outside of the outer walls is in the image.
constexpr double kConvertPadding = 0.25;  // m

double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

// Closed segments meet (touching counts: a line through a cell centre cuts it off).
bool meet(const Segment& s, Vec2 p, Vec2 q) {
  const double d1 = orient(s.a, s.b, p), d2 = orient(s.a, s.b, q);
  const double d3 = orient(p, q, s.a), d4 = orient(p, q, s.b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto on = [](Vec2 a, Vec2 b, Vec2 c, double d) {
    return d == 0.0 && std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
           c.y <= std::max(a.y, b.y);
  };
  return on(s.a, s.b, p, d1) || on(s.a, s.b, q, d2) || on(p, q, s.a, d3) || on(p, q, s.b, d4);
}

}  // namespace

// Long on purpose: one rasterization over the same cell arrays (the links walls cut, connected
// components, which are free, single-line walls drawn thick); it runs once per conversion.
// NOLINTNEXTLINE(readability-function-size)
OccupancyGrid grid_of(const Map& m, double res) {
  OccupancyGrid g;
  g.resolution = res;
  const double ox = std::floor((m.bounds.min_x - kConvertPadding) / res + 1e-9) * res;
  const double oy = std::floor((m.bounds.min_y - kConvertPadding) / res + 1e-9) * res;
  g.origin = {ox, oy, 0.0};
  g.cols = static_cast<int>(std::ceil((m.bounds.max_x + kConvertPadding - ox) / res - 1e-9));
  g.rows = static_cast<int>(std::ceil((m.bounds.max_y + kConvertPadding - oy) / res - 1e-9));
  const int rows = g.rows, cols = g.cols;
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  const auto centre = [&](int r, int c) { return Vec2{ox + (c + 0.5) * res, oy + (r + 0.5) * res}; };

  // Links between neighbouring cell centres that a line cuts: right (r, c)-(r, c+1), up (r, c)-(r+1, c).
  std::vector<uint8_t> cut_right(n, 0), cut_up(n, 0);
  const std::vector<Segment> solid = static_segments(m);
  for (const Segment& s : solid) {
    const int c0 = std::max(0, static_cast<int>(std::floor((std::min(s.a.x, s.b.x) - ox) / res)) - 1);
    const int c1 = std::min(cols - 1, static_cast<int>(std::floor((std::max(s.a.x, s.b.x) - ox) / res)) + 1);
    const int r0 = std::max(0, static_cast<int>(std::floor((std::min(s.a.y, s.b.y) - oy) / res)) - 1);
    const int r1 = std::min(rows - 1, static_cast<int>(std::floor((std::max(s.a.y, s.b.y) - oy) / res)) + 1);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * cols + c;
        if (c + 1 < cols && meet(s, centre(r, c), centre(r, c + 1))) cut_right[i] = 1;
        if (r + 1 < rows && meet(s, centre(r, c), centre(r + 1, c))) cut_up[i] = 1;
      }
  }

  // Connected components of the cell centres (4-neighbours over uncut links).
  std::vector<int> comp(n, -1);
  std::vector<std::size_t> sizes;
  std::vector<uint8_t> on_border;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (comp[seed] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    on_border.push_back(0);
    std::deque<std::size_t> todo{seed};
    comp[seed] = id;
    while (!todo.empty()) {
      const std::size_t i = todo.front();
      todo.pop_front();
      ++sizes[id];
      const int r = static_cast<int>(i / cols), c = static_cast<int>(i % cols);
      if (r == 0 || c == 0 || r == rows - 1 || c == cols - 1) on_border[id] = 1;
      const auto visit = [&](std::size_t j, bool cut) {
        if (!cut && comp[j] < 0) {
          comp[j] = id;
          todo.push_back(j);
        }
      };
      if (c + 1 < cols) visit(i + 1, cut_right[i]);
      if (c > 0) visit(i - 1, cut_right[i - 1]);
      if (r + 1 < rows) visit(i + cols, cut_up[i]);
      if (r > 0) visit(i - cols, cut_up[i - cols]);
    }
  }

  // Which components are free: the start area's; without one, the outside and the largest.
  std::vector<CellState> state_of(sizes.size(), CellState::occupied);
  int start_comp = -1;
  if (m.start_area && !m.start_area->sides.empty()) {
    Vec2 s{};
    for (const Segment& e : m.start_area->sides) s = s + e.a;
    s = (1.0 / static_cast<double>(m.start_area->sides.size())) * s;
    const int c = static_cast<int>(std::floor((s.x - ox) / res)), r = static_cast<int>(std::floor((s.y - oy) / res));
    if (r >= 0 && c >= 0 && r < rows && c < cols) start_comp = comp[static_cast<std::size_t>(r) * cols + c];
  }
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    if (on_border[k]) state_of[k] = start_comp >= 0 ? CellState::unknown : CellState::free;
  }
  if (start_comp >= 0) {
    state_of[static_cast<std::size_t>(start_comp)] = CellState::free;
  } else if (!sizes.empty()) {
    state_of[static_cast<std::size_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin())] = CellState::free;
  }
  g.cells.resize(n);
  for (std::size_t i = 0; i < n; ++i) g.cells[i] = state_of[static_cast<std::size_t>(comp[i])];

  // A wall given as a single line (free on both sides) would vanish between the centres: draw it
  // one cell thick. A face of a thick wall has its body on one side and is left as it is.
  const auto state = [&](Vec2 p) {
    const int c = static_cast<int>(std::floor((p.x - ox) / res)), r = static_cast<int>(std::floor((p.y - oy) / res));
    if (r < 0 || c < 0 || r >= rows || c >= cols) return static_cast<std::size_t>(-1);
    return static_cast<std::size_t>(r) * cols + c;
  };
  for (const Segment& s : solid) {
    const double len = length(s);
    const Vec2 u = (1.0 / len) * (s.b - s.a), nrm{-u.y, u.x};
    const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.25 * res))));
    // Sample midway between steps: an end point on a cell corner would pick a cell at random.
    for (int k = 0; k < steps; ++k) {
      const Vec2 p = s.a + (len * (k + 0.5) / steps) * u;
      const std::size_t here = state(p), left = state(p + (0.75 * res) * nrm), right = state(p - (0.75 * res) * nrm);
      if (here == static_cast<std::size_t>(-1) || left == static_cast<std::size_t>(-1) ||
          right == static_cast<std::size_t>(-1))
        continue;
      if (g.cells[left] != CellState::occupied && g.cells[right] != CellState::occupied)
        g.cells[here] = CellState::occupied;
    }
  }
  return g;
}

}  // namespace pp::map
