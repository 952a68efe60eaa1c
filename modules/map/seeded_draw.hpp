// Random draws reproducible from a seed on any standard library: std::mt19937_64 (whose output the
// standard fixes) and an own mapping to [0, 1), shared by the room generators.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>

namespace pp::map {

class SeededDraw {
 public:
  explicit SeededDraw(uint64_t seed) : rng_(seed) {}
  // Uniform in [0, 1) from the top 53 bits: the same on every standard library.
  double unit() { return static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + unit() * (hi - lo); }
  int index(int n) { return std::min(n - 1, static_cast<int>(unit() * n)); }

 private:
  std::mt19937_64 rng_;
};

}  // namespace pp::map
