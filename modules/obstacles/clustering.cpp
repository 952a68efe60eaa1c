// Euclidean clustering along the scan order (see clustering.hpp).
#include "obstacles/clustering.hpp"

#include <cmath>

namespace pp::obstacles {

namespace {

void close_cluster(const Vec2* points, uint32_t first, uint32_t count, Vec2 sensor, uint32_t min_points,
                   Clusters& out) noexcept {
  if (count < min_points || count == 0) return;
  if (out.count == Clusters::kCapacity) {
    ++out.dropped;
    return;
  }
  Cluster& c = out.items[out.count++];
  c.first = first;
  c.count = count;
  c.min_x = c.max_x = points[first].x;
  c.min_y = c.max_y = points[first].y;
  c.nearest = norm(points[first] - sensor);
  for (uint32_t i = first + 1; i < first + count; ++i) {
    const Vec2 p = points[i];
    c.min_x = std::fmin(c.min_x, p.x);
    c.max_x = std::fmax(c.max_x, p.x);
    c.min_y = std::fmin(c.min_y, p.y);
    c.max_y = std::fmax(c.max_y, p.y);
    c.nearest = std::fmin(c.nearest, norm(p - sensor));
  }
}

}  // namespace

void cluster_points(const Vec2* points, uint32_t n, Vec2 sensor, double gap, uint32_t min_points,
                    Clusters& out) noexcept {
  out.count = 0;
  out.dropped = 0;
  if (n == 0) return;
  uint32_t first = 0;
  const double gap2 = gap * gap;
  for (uint32_t i = 1; i < n; ++i) {
    const Vec2 step = points[i] - points[i - 1];
    if (dot(step, step) > gap2) {
      close_cluster(points, first, i - first, sensor, min_points, out);
      first = i;
    }
  }
  close_cluster(points, first, n - first, sensor, min_points, out);
}

}  // namespace pp::obstacles
