// Euclidean clustering of map-frame points along the scan order: a point joins the current cluster
// when it is within `gap` of the cluster's last point. Fixed capacity, no allocation.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "sensing/scan_points.hpp"

namespace pp::obstacles {

struct Cluster {
  uint32_t first = 0;  // index range into the point buffer given to the clusterer
  uint32_t count = 0;
  double min_x = 0.0, max_x = 0.0, min_y = 0.0, max_y = 0.0;  // axis-aligned extent (map frame)
  double nearest = 0.0;                                       // distance of the nearest point from the sensor (m)

  Vec2 box_centre() const noexcept { return {0.5 * (min_x + max_x), 0.5 * (min_y + max_y)}; }
  double extent_x() const noexcept { return max_x - min_x; }
  double extent_y() const noexcept { return max_y - min_y; }
};

struct Clusters {
  static constexpr uint32_t kCapacity = 128;
  uint32_t count = 0;
  uint32_t dropped = 0;  // clusters beyond capacity (not reported)
  Cluster items[kCapacity] = {};
};

// Clusters points[0..n) (in scan order) with at least min_points points each.
void cluster_points(const Vec2* points, uint32_t n, Vec2 sensor, double gap, uint32_t min_points,
                    Clusters& out) noexcept;

}  // namespace pp::obstacles
