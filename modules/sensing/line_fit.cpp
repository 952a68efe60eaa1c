// Total-least-squares line fit (see line_fit.hpp).
#include "sensing/line_fit.hpp"

#include <cmath>

namespace pp::sensing {

LineFit fit_line(const LineMoments& m) noexcept {
  LineFit f;
  if (m.n < 2.0) return f;
  const double mx = m.sx / m.n, my = m.sy / m.n;
  // Central second moments (scatter matrix of the points about their centroid).
  const double cxx = m.sxx - m.sx * mx;
  const double cyy = m.syy - m.sy * my;
  const double cxy = m.sxy - m.sx * my;
  if (cxx + cyy <= 1e-18) return f;  // all points coincide: no direction
  // The normal (cos a, sin a) minimises n^T C n: 2a = atan2(-2 cxy, cyy - cxx).
  double alpha = 0.5 * std::atan2(-2.0 * cxy, cyy - cxx);
  double r = mx * std::cos(alpha) + my * std::sin(alpha);
  if (r < 0.0) {
    r = -r;
    alpha += kPi;
  }
  f.ok = true;
  f.r = r;
  f.alpha = wrap_angle(alpha);
  const double half_sum = 0.5 * (cxx + cyy);
  const double half_diff = 0.5 * (cxx - cyy);
  const double lambda_min = half_sum - std::sqrt(half_diff * half_diff + cxy * cxy);
  f.rms = std::sqrt((lambda_min > 0.0 ? lambda_min : 0.0) / m.n);
  return f;
}

}  // namespace pp::sensing
