// Deterministic random numbers: std::mt19937_64's output sequence is fixed by the standard, but
// the std distributions are implementation-defined, so uniform and normal draws are made here from
// the raw 64-bit words. Same seed, same calls -> the same numbers on every standard library.
#pragma once

#include <cstdint>
#include <random>

namespace pp::sim {

class Rng {
 public:
  explicit Rng(uint64_t seed = 1) noexcept : engine_(seed) {}

  uint64_t next_u64() noexcept { return engine_(); }
  // Uniform in [0, 1), 53 bits.
  double uniform01() noexcept { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform01(); }
  // Standard normal (Box-Muller; the second value of each pair is kept for the next call).
  double normal() noexcept;

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace pp::sim
