// Line features extracted from one scan (robot frame), in scan order. Fixed capacity.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"

namespace pp::sensing {

struct Line {
  double r = 0.0;       // x cos(alpha) + y sin(alpha) = r, r >= 0 (robot frame, m)
  double alpha = 0.0;   // normal direction (rad, (-pi, pi])
  Vec2 a;               // endpoint: the first point (scan order) projected onto the line
  Vec2 b;               // endpoint: the last point projected onto the line
  uint32_t first = 0;   // index of the first point in the ScanPoints
  uint32_t last = 0;    // index of the last point (inclusive)
  uint32_t points = 0;  // points the fit used (merged lines: of every part)
  double rms = 0.0;     // fit residual (m)

  double length() const noexcept { return norm(b - a); }
  Segment segment() const noexcept { return {a, b}; }
};

struct Lines {
  static constexpr uint32_t kCapacity = 64;
  int64_t stamp_ns = 0;
  uint32_t count = 0;
  bool truncated = false;  // more lines were found than fit; the last ones in scan order are lost
  Line items[kCapacity] = {};
};

}  // namespace pp::sensing
