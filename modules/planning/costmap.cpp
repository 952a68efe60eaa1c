// Layer bookkeeping, laser marking/clearing with door-state inference, and the inflation pass.
#include "planning/costmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/grid_line.hpp"

namespace pp::planning {

namespace {

GridSpec spec_of(const map::Raster& r) {
  GridSpec g;
  g.origin_x = r.origin_x;
  g.origin_y = r.origin_y;
  g.resolution = r.resolution;
  g.rows = r.rows;
  g.cols = r.cols;
  return g;
}

bool finite_range(float r) { return std::isfinite(r); }

}  // namespace

Costmap::Costmap(const GridSpec& spec, const CostmapConfig& config)
    : spec_(spec), config_(config), edt_(spec.rows, spec.cols) {
  init();
}

Costmap::Costmap(const map::Raster& raster, const CostmapConfig& config)
    : spec_(spec_of(raster)), config_(config), edt_(raster.rows, raster.cols) {
  init();
  const size_t n = static_.size();
  for (size_t i = 0; i < n && i < raster.cells.size(); ++i) static_[i] = raster.cells[i] ? 1 : 0;
}

void Costmap::init() {
  const size_t n = static_cast<size_t>(spec_.rows) * spec_.cols;
  static_.assign(n, 0);
  door_id_.assign(n, -1);
  expiry_.assign(n, -std::numeric_limits<double>::infinity());
  static_dist_.assign(n, std::numeric_limits<float>::infinity());
  occupied_.assign(n, 0);
  dist_sq_.assign(n, 0.0f);
  clearance_.assign(n, 0.0f);
  cost_.assign(n, kFree);
  doors_.reserve(64);
}

void Costmap::set_static(int row, int col, bool occupied) {
  if (!in_grid(spec_, row, col)) return;
  static_[cell_index(spec_, row, col)] = occupied ? 1 : 0;
  static_dirty_ = true;
}

void Costmap::add_static_segment(const Segment& s) {
  trace_line(spec_, s.a, s.b, [&](int r, int c, double) {
    set_static(r, c, true);
    return true;
  });
}

int Costmap::add_door(const std::vector<Segment>& outline) {
  const int id = static_cast<int>(doors_.size());
  doors_.push_back(Door{});
  Door& door = doors_.back();
  auto claim = [&](int r, int c) {
    if (!in_grid(spec_, r, c)) return;
    int16_t& slot = door_id_[cell_index(spec_, r, c)];
    if (slot != id) {
      slot = static_cast<int16_t>(id);
      ++door.cells;
    }
  };
  if (outline.empty()) return id;
  double min_x = outline[0].a.x, max_x = min_x, min_y = outline[0].a.y, max_y = min_y;
  for (const Segment& s : outline) {
    for (Vec2 p : {s.a, s.b}) {
      min_x = std::min(min_x, p.x);
      max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y);
      max_y = std::max(max_y, p.y);
    }
  }
  // Interior: cell centres inside the polygon (crossing number over the outline's segments).
  const Cell lo = world_to_cell(spec_, {min_x, min_y});
  const Cell hi = world_to_cell(spec_, {max_x, max_y});
  for (int r = lo.row; r <= hi.row; ++r) {
    for (int c = lo.col; c <= hi.col; ++c) {
      const Vec2 p = cell_centre(spec_, r, c);
      bool inside = false;
      for (const Segment& s : outline) {
        if ((s.a.y > p.y) != (s.b.y > p.y)) {
          const double x = s.a.x + (p.y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y);
          if (x > p.x) inside = !inside;
        }
      }
      if (inside) claim(r, c);
    }
  }
  for (const Segment& s : outline) {
    trace_line(spec_, s.a, s.b, [&](int r, int c, double) {
      claim(r, c);
      return true;
    });
  }
  // The long axis through the centroid, spanning the outline: a beam crossing it went through the
  // doorway.
  Vec2 mean;
  for (const Segment& s : outline) mean = mean + s.a;
  mean = (1.0 / outline.size()) * mean;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const Segment& s : outline) {
    const Vec2 q = s.a - mean;
    sxx += q.x * q.x;
    syy += q.y * q.y;
    sxy += q.x * q.y;
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const Vec2 u{std::cos(angle), std::sin(angle)};
  double lo_t = 0.0, hi_t = 0.0;
  for (const Segment& s : outline) {
    const double t = dot(s.a - mean, u);
    lo_t = std::min(lo_t, t);
    hi_t = std::max(hi_t, t);
  }
  door.axis = {mean + lo_t * u, mean + hi_t * u};
  return id;
}

void Costmap::set_door_closed(int door, bool closed) noexcept {
  if (door >= 0 && door < door_count()) doors_[door].closed = closed;
}

bool Costmap::door_closed(int door) const noexcept { return door >= 0 && door < door_count() && doors_[door].closed; }

int Costmap::reopen_doors() noexcept {
  int n = 0;
  for (Door& d : doors_) {
    n += d.closed ? 1 : 0;
    d.closed = false;
  }
  return n;
}

int Costmap::door_at(int row, int col) const noexcept {
  if (!in_grid(spec_, row, col)) return -1;
  return door_id_[cell_index(spec_, row, col)];
}

int Costmap::door_near(Vec2 p, double radius) const noexcept {
  const int reach = static_cast<int>(std::ceil(radius / spec_.resolution));
  const Cell c0 = world_to_cell(spec_, p);
  int best = -1;
  double best_d2 = radius * radius;
  for (int r = c0.row - reach; r <= c0.row + reach; ++r) {
    for (int c = c0.col - reach; c <= c0.col + reach; ++c) {
      const int d = door_at(r, c);
      if (d < 0) continue;
      const Vec2 q = cell_centre(spec_, r, c);
      const double d2 = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
      if (d2 <= best_d2) {
        best_d2 = d2;
        best = d;
      }
    }
  }
  return best;
}

void Costmap::clear_ray(Vec2 from, Vec2 to, int skip_index) noexcept {
  trace_line(spec_, from, to, [&](int r, int c, double) {
    if (!in_grid(spec_, r, c)) return false;  // the grid never re-enters once left
    const int i = cell_index(spec_, r, c);
    if (i != skip_index) expiry_[i] = -std::numeric_limits<double>::infinity();
    return true;
  });
}

namespace {
bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}
}  // namespace

void Costmap::count_passes(Vec2 from, Vec2 to, int hit_door) noexcept {
  // A beam passes a door when it crosses the door's long axis (a beam grazing along its face does not).
  for (int d = 0; d < door_count(); ++d) {
    if (d == hit_door) continue;
    const Door& door = doors_[d];
    if (segments_cross(from, to, door.axis.a, door.axis.b)) ++doors_[d].passes;
  }
}

void Costmap::mark_scan(const Pose2& laser_pose, const msgs::LaserScan& scan, double now_s,
                        const msgs::Obstacles* moving) noexcept {
  refresh_static();
  const uint32_t n_moving =
      moving && !config_.mark_dynamic ? std::min<uint32_t>(moving->count, msgs::Obstacles::kMaxObstacles) : 0u;
  const auto on_moving = [&](Vec2 p) noexcept {
    for (uint32_t k = 0; k < n_moving; ++k) {
      const msgs::Obstacle& o = moving->items[k];
      if (!o.dynamic || !std::isfinite(o.x) || !std::isfinite(o.y)) continue;
      const double reach = 0.5 * std::hypot(o.length, o.width) + config_.dynamic_margin;
      if (norm(p - Vec2{o.x, o.y}) <= reach) return true;
    }
    return false;
  };
  for (Door& d : doors_) {
    d.hits = 0;
    d.passes = 0;
  }
  const bool doors = config_.infer_doors && !doors_.empty();
  const Vec2 origin = position(laser_pose);
  const uint32_t n = std::min<uint32_t>(scan.count, msgs::LaserScan::kMaxBeams);
  uint32_t n_marks = 0;
  const double margin = spec_.resolution;  // keep the cell just before the endpoint
  for (uint32_t i = 0; i < n; ++i) {
    const double angle = laser_pose.theta + scan.angle_min + i * scan.angle_increment;
    const Vec2 dir{std::cos(angle), std::sin(angle)};
    const float range = scan.ranges[i];
    const bool valid = finite_range(range) && range >= scan.range_min && range <= scan.range_max;
    if (!valid) {
      if (config_.clear_on_no_return) {
        clear_ray(origin, origin + config_.clear_range * dir, -1);
        if (doors) count_passes(origin, origin + config_.clear_range * dir, -1);
      }
      continue;
    }
    const Vec2 end = origin + static_cast<double>(range) * dir;
    const Cell ec = world_to_cell(spec_, end);
    const int end_index = in_grid(spec_, ec.row, ec.col) ? cell_index(spec_, ec.row, ec.col) : -1;
    const double clear_to = std::min<double>(range - margin, config_.clear_range);
    if (clear_to > 0.0) clear_ray(origin, origin + clear_to * dir, end_index);
    // Returns the map explains (walls, door jambs) are neither obstacles nor evidence of a closed door.
    const bool explained =
        end_index < 0 || static_dist_[end_index] <= config_.static_explained_radius || (n_moving > 0 && on_moving(end));
    const int hit_door = (!explained && range <= config_.mark_range) ? door_id_[end_index] : -1;
    if (doors) {
      if (hit_door >= 0) ++doors_[hit_door].hits;
      if (clear_to > 0.0) count_passes(origin, origin + clear_to * dir, hit_door);
    }
    if (explained || range > config_.mark_range) continue;
    marks_[n_marks++] = end_index;
  }
  // Marking after all clearing: an oblique beam must not clear a cell another beam of the same scan
  // ended in (surfaces seen at a grazing angle would otherwise vanish).
  for (uint32_t k = 0; k < n_marks; ++k) {
    double& e = expiry_[marks_[k]];
    e = std::max(e, now_s + config_.obstacle_decay_s);
  }
  if (!doors) return;
  for (Door& d : doors_) {
    if (d.hits >= config_.door_min_beams && d.hits >= 2 * d.passes)
      d.closed = true;
    else if (d.passes >= config_.door_min_beams && d.passes >= 2 * d.hits)
      d.closed = false;
  }
}

void Costmap::mark_box(double cx, double cy, double half_x, double half_y, double until_s) noexcept {
  const Cell lo = world_to_cell(spec_, {cx - half_x, cy - half_y});
  const Cell hi = world_to_cell(spec_, {cx + half_x, cy + half_y});
  for (int r = std::max(lo.row, 0); r <= std::min(hi.row, spec_.rows - 1); ++r) {
    for (int c = std::max(lo.col, 0); c <= std::min(hi.col, spec_.cols - 1); ++c) {
      double& e = expiry_[cell_index(spec_, r, c)];
      e = std::max(e, until_s);
    }
  }
}

void Costmap::mark_obstacles(const msgs::Obstacles& obstacles, double now_s) noexcept {
  const uint32_t n = std::min<uint32_t>(obstacles.count, msgs::Obstacles::kMaxObstacles);
  for (uint32_t i = 0; i < n; ++i) {
    const msgs::Obstacle& o = obstacles.items[i];
    if (o.dynamic && !config_.mark_dynamic) continue;
    if (!std::isfinite(o.x) || !std::isfinite(o.y)) continue;
    mark_box(o.x, o.y, 0.5 * std::max(o.length, 0.0), 0.5 * std::max(o.width, 0.0), now_s + config_.tracked_decay_s);
  }
}

void Costmap::mark_disc(Vec2 centre, double radius, double until_s) noexcept {
  const int reach = static_cast<int>(std::ceil(radius / spec_.resolution));
  const Cell c0 = world_to_cell(spec_, centre);
  for (int r = c0.row - reach; r <= c0.row + reach; ++r) {
    for (int c = c0.col - reach; c <= c0.col + reach; ++c) {
      if (!in_grid(spec_, r, c)) continue;
      const Vec2 q = cell_centre(spec_, r, c);
      if (norm(q - centre) > radius) continue;
      double& e = expiry_[cell_index(spec_, r, c)];
      e = std::max(e, until_s);
    }
  }
}

void Costmap::clear_obstacles() noexcept {
  std::fill(expiry_.begin(), expiry_.end(), -std::numeric_limits<double>::infinity());
}

bool Costmap::obstacle_marked(int row, int col, double now_s) const noexcept {
  return in_grid(spec_, row, col) && expiry_[cell_index(spec_, row, col)] > now_s;
}

uint8_t Costmap::cost_from_clearance(double d) const noexcept {
  if (d < config_.lethal_radius) return kLethal;
  if (d >= config_.preferred_radius) return kFree;
  const double span = config_.preferred_radius - config_.lethal_radius;
  const double t = (config_.preferred_radius - d) / span;
  const double c = kMaxInflated * t * t;
  return static_cast<uint8_t>(std::clamp(std::lround(c), 1L, static_cast<long>(kMaxInflated)));
}

void Costmap::refresh_static() noexcept {
  if (!static_dirty_) return;
  // Distance to walls and cabinets only (not doors): what "explained by the map" means.
  const size_t n = static_.size();
  const double res = spec_.resolution;
  edt_.compute(static_.data(), dist_sq_.data());
  for (size_t i = 0; i < n; ++i) {
    static_dist_[i] = static_[i] ? 0.0f : static_cast<float>(std::sqrt(dist_sq_[i]) * res - 0.5 * res);
  }
  static_dirty_ = false;
}

void Costmap::update(double now_s) noexcept {
  const size_t n = static_.size();
  const double res = spec_.resolution;
  refresh_static();
  for (size_t i = 0; i < n; ++i) {
    const int d = door_id_[i];
    occupied_[i] = (static_[i] || (d >= 0 && doors_[d].closed) || expiry_[i] > now_s) ? 1 : 0;
  }
  edt_.compute(occupied_.data(), dist_sq_.data());
  for (size_t i = 0; i < n; ++i) {
    if (occupied_[i]) {
      clearance_[i] = 0.0f;
      cost_[i] = kOccupied;
      continue;
    }
    const double d = std::sqrt(static_cast<double>(dist_sq_[i])) * res - 0.5 * res;
    clearance_[i] = static_cast<float>(d);
    cost_[i] = cost_from_clearance(d);
  }
}

uint8_t Costmap::cost(int row, int col) const noexcept {
  if (!in_grid(spec_, row, col)) return kOccupied;
  return cost_[cell_index(spec_, row, col)];
}

uint8_t Costmap::cost_at(Vec2 p) const noexcept {
  const Cell c = world_to_cell(spec_, p);
  return cost(c.row, c.col);
}

double Costmap::clearance(int row, int col) const noexcept {
  if (!in_grid(spec_, row, col)) return 0.0;
  return clearance_[cell_index(spec_, row, col)];
}

double Costmap::clearance_at(Vec2 p) const noexcept {
  const Cell c = world_to_cell(spec_, p);
  return clearance(c.row, c.col);
}

bool Costmap::static_occupied(int row, int col) const noexcept {
  if (!in_grid(spec_, row, col)) return true;
  const int i = cell_index(spec_, row, col);
  const int d = door_id_[i];
  return static_[i] || (d >= 0 && doors_[d].closed);
}

uint32_t Costmap::collect_occupied(Vec2 centre, double radius, Vec2* out, uint32_t max,
                                   bool obstacles_only) const noexcept {
  const int reach = static_cast<int>(std::ceil(radius / spec_.resolution));
  const Cell c0 = world_to_cell(spec_, centre);
  uint32_t k = 0;
  for (int r = c0.row - reach; r <= c0.row + reach && k < max; ++r) {
    for (int c = c0.col - reach; c <= c0.col + reach && k < max; ++c) {
      if (!in_grid(spec_, r, c) || !occupied_[cell_index(spec_, r, c)]) continue;
      if (obstacles_only && static_[cell_index(spec_, r, c)]) continue;
      const Vec2 q = cell_centre(spec_, r, c);
      if (norm(q - centre) <= radius) out[k++] = q;
    }
  }
  return k;
}

}  // namespace pp::planning
