// Side-wall line fits in the corridor frame (least squares t = a + b s, one outlier pass).
#include "mission/corridor_fit.hpp"

#include <cmath>

namespace pp::mission {

namespace {

struct SideFit {
  int n = 0;
  double a = 0.0, b = 0.0;
};

// Fits t = a + b (s - s_ref) to the points of one side; `sign` +1 left, -1 right.
SideFit fit_side(const sensing::ScanPoints& scan, const Pose2& to_corridor, const CorridorWindow& w,
                 double sign) noexcept {
  SideFit fit;
  double centre = sign * w.half_width;
  double band = w.band;
  for (int pass = 0; pass < 2; ++pass) {
    double n = 0, ss = 0, st = 0, sss = 0, sst = 0;
    for (uint32_t i = 0; i < scan.count; ++i) {
      const Vec2 q = transform(to_corridor, scan.items[i].p);
      if (q.x < w.s_min || q.x > w.s_max) continue;
      const double expected = pass == 0 ? centre : fit.a + fit.b * (q.x - w.s_ref);
      if (std::fabs(q.y - expected) > band) continue;
      const double s = q.x - w.s_ref;
      n += 1;
      ss += s;
      st += q.y;
      sss += s * s;
      sst += s * q.y;
    }
    if (n < CorridorFit::kMinPoints) {
      if (pass == 0) return fit;
      break;
    }
    const double den = n * sss - ss * ss;
    fit.n = static_cast<int>(n);
    if (std::fabs(den) < 1e-9) {
      fit.a = st / n;
      fit.b = 0.0;
    } else {
      fit.b = (n * sst - ss * st) / den;
      fit.a = (st - fit.b * ss) / n;
    }
    band = 0.06;  // second pass: only points close to the first fit
  }
  return fit;
}

}  // namespace

CorridorFit fit_corridor(const sensing::ScanPoints& scan, const Pose2& corridor,
                         const CorridorWindow& window) noexcept {
  const Pose2 to_corridor = inverse(corridor);
  CorridorFit out;
  const SideFit l = fit_side(scan, to_corridor, window, 1.0);
  const SideFit r = fit_side(scan, to_corridor, window, -1.0);
  out.left_points = l.n;
  out.left_offset = l.a;
  out.left_slope = l.b;
  out.right_points = r.n;
  out.right_offset = r.a;
  out.right_slope = r.b;
  return out;
}

}  // namespace pp::mission
