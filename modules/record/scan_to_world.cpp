// Laser beams to map points for the pictures, honouring "no return" readings (pico-facts.md):
// a range outside [range_min, range_max] is no obstacle and is not drawn.
#include <cmath>

#include "record/recorder.hpp"

namespace pp::record {

void scan_to_world(const float* ranges, std::size_t count, double angle_min, double angle_increment, double range_min,
                   double range_max, const Pose2& pose, std::vector<Vec2>& out) {
  for (std::size_t i = 0; i < count; ++i) {
    const double r = ranges[i];
    if (!std::isfinite(r) || r < range_min || r > range_max) continue;
    const double a = angle_min + static_cast<double>(i) * angle_increment;
    out.push_back(transform(pose, {r * std::cos(a), r * std::sin(a)}));
  }
}

}  // namespace pp::record
