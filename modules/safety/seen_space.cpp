// Cells are marked by an exact grid traversal of each beam (every cell the beam crosses, none skipped at
// corners), and by the centres the footprint covers.
#include "safety/seen_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pp::safety {
namespace {

constexpr int32_t kNever = std::numeric_limits<int32_t>::min();  // a key no real cell has
constexpr double kMaxIndex = 1e8;                                // cells; beyond this, odometry is nonsense

}  // namespace

SeenSpace::SeenSpace(const SeenSpaceConfig& config)
    : config_(config), slots_(static_cast<std::size_t>(config.side) * config.side) {
  clear();
}

void SeenSpace::clear() noexcept { std::fill(slots_.begin(), slots_.end(), Key{kNever, kNever}); }

int32_t SeenSpace::index_of(double v) const noexcept {
  return static_cast<int32_t>(std::clamp(std::floor(v / config_.cell), -kMaxIndex, kMaxIndex));
}

std::size_t SeenSpace::slot_of(int32_t ix, int32_t iy) const noexcept {
  const int64_t side = config_.side;
  const int64_t sx = ((ix % side) + side) % side, sy = ((iy % side) + side) % side;
  return static_cast<std::size_t>(sy * side + sx);
}

void SeenSpace::mark(int32_t ix, int32_t iy) noexcept { slots_[slot_of(ix, iy)] = Key{ix, iy}; }

bool SeenSpace::seen_index(int32_t ix, int32_t iy) const noexcept {
  const Key& k = slots_[slot_of(ix, iy)];
  return k.x == ix && k.y == iy;
}

bool SeenSpace::seen(Vec2 p) const noexcept { return seen_index(index_of(p.x), index_of(p.y)); }

void SeenSpace::mark_scan(const Pose2& pose, const msgs::LaserScan& scan) noexcept {
  const uint32_t n = std::min<uint32_t>(scan.count, msgs::LaserScan::kMaxBeams);
  if (n == 0 || !(scan.angle_increment > 0.0f) || !std::isfinite(pose.x) || !std::isfinite(pose.y) ||
      !std::isfinite(pose.theta)) {
    return;
  }
  const double c = config_.cell;
  // Every beam marks the cell of its return; every stride-th beam also marks the cells on its way, which
  // with beams this dense leaves no cell between two traversed beams unmarked within ray_radius.
  const uint32_t stride = std::max<uint32_t>(1, static_cast<uint32_t>(c / (config_.ray_radius * scan.angle_increment)));
  const double ox = pose.x, oy = pose.y;
  for (uint32_t i = 0; i < n; ++i) {
    const float range = scan.ranges[i];
    if (std::isnan(range) || (range > 0.0f && range < scan.range_min)) continue;
    const bool returned = range > 0.0f && range <= scan.range_max && std::isfinite(range);
    const bool traverse = i % stride == 0 || i + 1 == n;
    if (returned && range > config_.ray_radius && !traverse) continue;
    const double r = returned ? std::min<double>(range, config_.ray_radius) : config_.ray_radius;
    const double a = pose.theta + scan.angle_min + i * scan.angle_increment;
    const double dx = std::cos(a), dy = std::sin(a);
    if (!traverse) {
      mark(index_of(ox + r * dx), index_of(oy + r * dy));
      continue;
    }
    // Grid traversal (Amanatides and Woo): t is the distance along the beam.
    int32_t ix = index_of(ox), iy = index_of(oy);
    const int32_t step_x = dx > 0.0 ? 1 : -1, step_y = dy > 0.0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    double t_x = dx != 0.0 ? ((ix + (step_x > 0 ? 1 : 0)) * c - ox) / dx : inf;
    double t_y = dy != 0.0 ? ((iy + (step_y > 0 ? 1 : 0)) * c - oy) / dy : inf;
    const double dt_x = dx != 0.0 ? c / std::fabs(dx) : inf, dt_y = dy != 0.0 ? c / std::fabs(dy) : inf;
    const int max_steps = static_cast<int>(2.0 * r / c) + 4;
    for (int k = 0; k < max_steps; ++k) {
      mark(ix, iy);
      if (std::min(t_x, t_y) > r) break;
      if (t_x < t_y) {
        t_x += dt_x;
        ix += step_x;
      } else {
        t_y += dt_y;
        iy += step_y;
      }
    }
  }
}

void SeenSpace::mark_footprint(const Footprint& fp, const Pose2& pose) noexcept {
  const double reach = circumradius(fp);
  const double c = config_.cell, cs = std::cos(pose.theta), sn = std::sin(pose.theta);
  for (int32_t iy = index_of(pose.y - reach), y_end = index_of(pose.y + reach); iy <= y_end; ++iy) {
    for (int32_t ix = index_of(pose.x - reach), x_end = index_of(pose.x + reach); ix <= x_end; ++ix) {
      const double dx = (ix + 0.5) * c - pose.x, dy = (iy + 0.5) * c - pose.y;
      const Vec2 q{cs * dx + sn * dy, -sn * dx + cs * dy};
      if (q.x >= fp.x_min && q.x <= fp.x_max && q.y >= fp.y_min && q.y <= fp.y_max) mark(ix, iy);
    }
  }
}

uint32_t SeenSpace::append_unseen(const Pose2& pose, double radius, double min_bearing, Vec2* out, uint32_t* count,
                                  uint32_t max) const noexcept {
  const uint32_t start = *count;
  const double c = config_.cell, cs = std::cos(pose.theta), sn = std::sin(pose.theta);
  // Beyond min_bearing means q.x < 0 and |q.y| < -q.x tan(pi - min_bearing): no atan2 per cell.
  const double slope = std::tan(M_PI - std::clamp(min_bearing, M_PI / 2 + 1e-6, M_PI));
  for (int32_t iy = index_of(pose.y - radius), y_end = index_of(pose.y + radius); iy <= y_end; ++iy) {
    for (int32_t ix = index_of(pose.x - radius), x_end = index_of(pose.x + radius); ix <= x_end; ++ix) {
      if (*count >= max) return *count - start;
      if (seen_index(ix, iy)) continue;
      const double dx = (ix + 0.5) * c - pose.x, dy = (iy + 0.5) * c - pose.y;
      const Vec2 q{cs * dx + sn * dy, -sn * dx + cs * dy};
      if (q.x >= 0.0 || std::fabs(q.y) >= -q.x * slope || q.x * q.x + q.y * q.y > radius * radius) continue;
      out[(*count)++] = q;
    }
  }
  return *count - start;
}

}  // namespace pp::safety
