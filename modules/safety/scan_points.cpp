// Beam-to-point conversion. The cos/sin table is cached because the angles of a laser never change
// in practice and 1000 sin/cos per scan would dominate the monitor's cycle.
#include "safety/scan_points.hpp"

#include <cmath>

namespace pp::safety {

ScanPoints::ScanPoints() : points_(msgs::LaserScan::kMaxBeams), directions_(msgs::LaserScan::kMaxBeams) {}

void ScanPoints::update_directions(const msgs::LaserScan& scan) noexcept {
  if (direction_count_ == scan.count && angle_min_ == scan.angle_min && angle_increment_ == scan.angle_increment) {
    return;
  }
  for (uint32_t i = 0; i < scan.count; ++i) {
    const double a = scan.angle_min + i * scan.angle_increment;
    directions_[i] = {std::cos(a), std::sin(a)};
  }
  angle_min_ = scan.angle_min;
  angle_increment_ = scan.angle_increment;
  direction_count_ = scan.count;
}

ScanSummary ScanPoints::convert(const msgs::LaserScan& scan, const Footprint& footprint,
                                double self_hit_depth) noexcept {
  ScanSummary summary;
  size_ = 0;
  stamp_ns_ = scan.header.stamp_ns;
  summary.beams = scan.count;
  const double rmin = scan.range_min, rmax = scan.range_max;
  summary.well_formed = scan.count > 0 && scan.count <= msgs::LaserScan::kMaxBeams && std::isfinite(scan.angle_min) &&
                        std::isfinite(scan.angle_increment) && std::fabs(scan.angle_min) <= 2.0 * kPi &&
                        std::fabs(scan.angle_increment) * (scan.count - 1.0) <= 2.0 * kPi + 1e-9 &&
                        std::isfinite(rmin) && std::isfinite(rmax) && rmin >= 0.0 && rmax > rmin;
  if (!summary.well_formed) return summary;
  update_directions(scan);
  for (uint32_t i = 0; i < scan.count; ++i) {
    const double r = scan.ranges[i];
    if (std::isfinite(r)) ++summary.finite;
    if (!(r >= rmin && r <= rmax)) continue;  // also rejects NaN
    const Vec2 p = r * directions_[i];
    if (signed_distance(footprint, p) < -self_hit_depth) continue;
    points_[size_++] = p;
  }
  summary.valid = static_cast<uint32_t>(size_);
  return summary;
}

}  // namespace pp::safety
