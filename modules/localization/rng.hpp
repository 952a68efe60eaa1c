// Deterministic random numbers for the filter: std::mt19937_64's raw output is fixed by the
// standard, but std::*_distribution is not, so uniform and normal draws are derived here.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace pp::localization {

class Rng {
 public:
  explicit Rng(uint64_t seed) noexcept : engine_(seed) {}

  // Uniform in [0, 1).
  double uniform() noexcept { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n); n > 0.
  uint64_t below(uint64_t n) noexcept {
    const uint64_t k = static_cast<uint64_t>(uniform() * static_cast<double>(n));
    return k < n ? k : n - 1;
  }
  // Standard normal (Marsaglia's polar method, no trigonometry; the second value of each pair
  // is kept for the next call).
  double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }
  double normal(double sigma) noexcept { return sigma * normal(); }
  // Approximately normal (Irwin-Hall: the sum of four 16-bit uniforms from one draw, scaled to
  // unit variance; tails end at +-3.46): for motion noise, where speed matters more than tails.
  double normal_fast(double sigma) noexcept {
    const uint64_t r = engine_();
    const double sum = static_cast<double>((r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48));
    // Each term is uniform on {0..65535}: mean 32767.5, variance (65536^2 - 1) / 12.
    constexpr double kMean = 4.0 * 32767.5;
    constexpr double kInvStd = 1.0 / 37837.22724;  // 1 / sqrt(4 * (65536^2 - 1) / 12)
    return sigma * (sum - kMean) * kInvStd;
  }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace pp::localization
