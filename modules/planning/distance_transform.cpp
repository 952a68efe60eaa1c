// Two separable passes of the 1-D squared distance transform (lower envelope of parabolas).
#include "planning/distance_transform.hpp"

#include <algorithm>

namespace pp::planning {

namespace {
constexpr float kFar = 1e20f;
}

DistanceTransform::DistanceTransform(int rows, int cols) : rows_(rows), cols_(cols) {
  const int n = std::max(rows, cols) + 1;
  column_.assign(static_cast<size_t>(rows) * cols, kFar);
  f_.assign(n, kFar);
  d_.assign(n, kFar);
  v_.assign(n, 0);
  z_.assign(n + 1, 0.0f);
}

void DistanceTransform::transform_1d(const float* f, int n, float* d) noexcept {
  int k = 0;
  v_[0] = 0;
  z_[0] = -kFar;
  z_[1] = kFar;
  for (int q = 1; q < n; ++q) {
    if (f[q] >= kFar) continue;  // no parabola from an unreached cell
    if (f[v_[k]] >= kFar) {      // the first real parabola replaces the placeholder
      v_[0] = q;
      k = 0;
      z_[0] = -kFar;
      z_[1] = kFar;
      continue;
    }
    float s;
    for (;;) {
      const int p = v_[k];
      s = ((f[q] + static_cast<float>(q) * q) - (f[p] + static_cast<float>(p) * p)) / (2.0f * (q - p));
      if (s <= z_[k] && k > 0) {
        --k;
        continue;
      }
      break;
    }
    ++k;
    v_[k] = q;
    z_[k] = s;
    z_[k + 1] = kFar;
  }
  if (f[v_[0]] >= kFar) {
    for (int q = 0; q < n; ++q) d[q] = kFar;
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z_[k + 1] < static_cast<float>(q)) ++k;
    const float dq = static_cast<float>(q - v_[k]);
    d[q] = dq * dq + f[v_[k]];
  }
}

void DistanceTransform::compute(const uint8_t* occupied, float* out_sq) noexcept {
  // Pass 1: along each column (over rows).
  for (int c = 0; c < cols_; ++c) {
    for (int r = 0; r < rows_; ++r) f_[r] = occupied[r * cols_ + c] ? 0.0f : kFar;
    transform_1d(f_.data(), rows_, d_.data());
    for (int r = 0; r < rows_; ++r) column_[r * cols_ + c] = d_[r];
  }
  // Pass 2: along each row, over the column results.
  for (int r = 0; r < rows_; ++r) {
    transform_1d(&column_[static_cast<size_t>(r) * cols_], cols_, &out_sq[static_cast<size_t>(r) * cols_]);
  }
}

}  // namespace pp::planning
