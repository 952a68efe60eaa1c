// The particle filter of the localizer (Monte Carlo localization): omnidirectional motion model,
// likelihood-field sensor model with a hit/random mixture, low-variance resampling to a
// KLD-adaptive sample count, and random injection into the map's free space for recovery.
// All arrays are sized for max_particles at construction; no call allocates.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "localization/likelihood_field.hpp"
#include "localization/localization_params.hpp"
#include "localization/rng.hpp"
#include "map/map.hpp"

namespace pp::localization {

struct ParticleStats {
  Pose2 mean;                 // weighted mean of every particle (circular mean for heading)
  Pose2 mode;                 // weighted mean of the particles near the heaviest one
  double spread_xy = 0.0;     // m: sqrt(var x + var y) over every particle
  double spread_theta = 0.0;  // rad: circular standard deviation of the headings
  double cov[9] = {};         // about the mean, row-major over (x, y, theta)
  double neff = 0.0;          // effective sample size
};

class ParticleFilter {
 public:
  ParticleFilter(const LikelihoodField& field, const LocalizationParams& params,
                 const std::optional<map::Polygon>& start_area);

  // max_particles uniform over the start area (over the free space when the map has none),
  // headings uniform over [-pi, pi).
  void init_start_area(Rng& rng) noexcept;
  // max_particles uniform over the free space of the map, headings uniform.
  void init_free_space(Rng& rng) noexcept;
  // `count` particles (clamped to [min_particles, max_particles]) normally distributed around
  // pose: a restart on a hypothesis found elsewhere (the global check).
  void init_around(const Pose2& pose, double sigma_xy, double sigma_theta, int count, Rng& rng) noexcept;
  // Moves every particle by the robot-frame delta plus sampled noise; `jitter` adds the
  // configured floor (used while updating without motion).
  void predict(const Pose2& delta, bool jitter, Rng& rng) noexcept;
  // Multiplies the weights by the sensor model of `count` robot-frame beam end points
  // (laser offset already applied) with hit std `sigma`. Returns the mean per-beam likelihood
  // under the prior weights, normalised to (0, 1]: the recovery logic's average likelihood.
  double weigh(const double* bx, const double* by, int count, double sigma) noexcept;
  void compute_stats() noexcept;
  // Low-variance resampling when Neff < ratio * size, to the KLD-adaptive count; each new
  // particle is replaced by a random free-space one with probability inject. Returns true when
  // it resampled.
  bool resample_if_needed(double inject, Rng& rng) noexcept;

  const ParticleStats& stats() const noexcept { return stats_; }
  int size() const noexcept { return n_; }
  double x(int i) const noexcept { return x_[static_cast<size_t>(i)]; }
  double y(int i) const noexcept { return y_[static_cast<size_t>(i)]; }
  double theta(int i) const noexcept { return t_[static_cast<size_t>(i)]; }
  double weight(int i) const noexcept { return w_[static_cast<size_t>(i)]; }
  // Overwrites the set (tests); weights become uniform.
  void set_particles(const Pose2* poses, int count) noexcept;

  // The KLD-sampling bound: particles needed for `bins` occupied histogram bins.
  static double kld_bound(int bins, double epsilon, double z) noexcept;

 private:
  Pose2 sample_free(Rng& rng) const noexcept;
  Pose2 sample_start(Rng& rng) const noexcept;
  // max_particles poses from sample(), equally weighted.
  template <typename Sample>
  void spread(Sample&& sample) noexcept;
  void set_sigma(double sigma) noexcept;
  void set(int i, double x, double y, double theta) noexcept;
  bool insert_bin(double x, double y, double theta) noexcept;

  const LikelihoodField& field_;
  LocalizationParams params_;
  std::vector<Vec2> start_polygon_;  // vertices
  map::Bounds start_box_{};
  int n_ = 0;
  std::vector<double> x_, y_, t_, w_;
  std::vector<double> cos_, sin_;  // of t_, kept current by every writer of t_
  std::vector<double> nx_, ny_, nt_, nc_, ns_;
  std::vector<double> loglik_;
  std::vector<double> logw_;      // log of w_, kept alongside (saves a log per particle and update)
  std::vector<float> lut_;        // log-likelihood by coarse distance step (LikelihoodField::kCoarseStepMm)
  std::vector<float> gbx_, gby_;  // beam end points in grid units (scratch)
  double lut_sigma_ = -1.0;
  std::vector<uint64_t> bin_keys_;
  std::vector<uint32_t> bin_stamps_;
  uint32_t bin_generation_ = 0;
  ParticleStats stats_;
};

}  // namespace pp::localization
