// The global path as the controller follows it: a polyline with arc lengths, where the robot is
// along it (projection searched near the last progress so a path that folds back does not make the
// robot jump ahead), and points and headings at a given arc length.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "msgs/path.hpp"

namespace pp::control {

struct Projection {
  double s = 0.0;         // arc length of the closest point
  Vec2 point;             // the closest point
  double distance = 0.0;  // from the query point
  uint32_t segment = 0;   // points[segment] -> points[segment + 1]
};

class PathTracker {
 public:
  void set(const msgs::Path& path) noexcept;
  void clear() noexcept { count_ = 0; }
  bool empty() const noexcept { return count_ == 0; }
  uint32_t size() const noexcept { return count_; }
  double length() const noexcept { return count_ ? cum_[count_ - 1] : 0.0; }
  Vec2 end() const noexcept { return count_ ? pts_[count_ - 1] : Vec2{}; }
  double end_theta() const noexcept { return end_theta_; }

  // Closest point among segments overlapping the arc range [s_from, s_to].
  Projection project(Vec2 p, double s_from, double s_to) const noexcept;
  Vec2 point_at(double s) const noexcept;
  double heading_at(double s) const noexcept;  // direction of the segment containing s

 private:
  uint32_t segment_at(double s) const noexcept;

  uint32_t count_ = 0;
  Vec2 pts_[msgs::Path::kMaxPoses];
  double cum_[msgs::Path::kMaxPoses] = {};
  double end_theta_ = 0.0;
};

}  // namespace pp::control
