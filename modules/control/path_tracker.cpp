// Arc-length bookkeeping and windowed projection.
#include "control/path_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace pp::control {

void PathTracker::set(const msgs::Path& path) noexcept {
  const uint32_t n = std::min<uint32_t>(path.count, msgs::Path::kMaxPoses);
  count_ = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const Vec2 p = position(path.poses[i]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    if (count_ > 0 && norm(p - pts_[count_ - 1]) < 1e-9) continue;  // duplicate
    pts_[count_] = p;
    cum_[count_] = count_ == 0 ? 0.0 : cum_[count_ - 1] + norm(p - pts_[count_ - 1]);
    ++count_;
  }
  end_theta_ = n ? path.poses[n - 1].theta : 0.0;
}

uint32_t PathTracker::segment_at(double s) const noexcept {
  if (count_ < 2) return 0;
  const double* it = std::upper_bound(cum_, cum_ + count_, s);
  const uint32_t k = static_cast<uint32_t>(it - cum_);
  return std::min<uint32_t>(k == 0 ? 0 : k - 1, count_ - 2);
}

Projection PathTracker::project(Vec2 p, double s_from, double s_to) const noexcept {
  Projection best;
  if (count_ == 0) return best;
  if (count_ == 1) {
    best.point = pts_[0];
    best.distance = norm(p - pts_[0]);
    return best;
  }
  const uint32_t first = segment_at(std::max(0.0, s_from));
  const uint32_t last = segment_at(std::min(length(), s_to));
  best.distance = 1e300;
  for (uint32_t i = first; i <= last; ++i) {
    const Vec2 a = pts_[i], d = pts_[i + 1] - a;
    const double l2 = dot(d, d);
    double t = l2 > 0.0 ? dot(p - a, d) / l2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 q = a + t * d;
    const double dist = norm(p - q);
    if (dist < best.distance) {
      best.distance = dist;
      best.point = q;
      best.s = cum_[i] + t * (cum_[i + 1] - cum_[i]);
      best.segment = i;
    }
  }
  return best;
}

Vec2 PathTracker::point_at(double s) const noexcept {
  if (count_ == 0) return {};
  if (count_ == 1 || s <= 0.0) return pts_[0];
  if (s >= length()) return pts_[count_ - 1];
  const uint32_t i = segment_at(s);
  const double l = cum_[i + 1] - cum_[i];
  const double t = l > 0.0 ? (s - cum_[i]) / l : 0.0;
  return pts_[i] + t * (pts_[i + 1] - pts_[i]);
}

double PathTracker::heading_at(double s) const noexcept {
  if (count_ < 2) return end_theta_;
  const uint32_t i = segment_at(std::clamp(s, 0.0, length()));
  const Vec2 d = pts_[i + 1] - pts_[i];
  return std::atan2(d.y, d.x);
}

}  // namespace pp::control
