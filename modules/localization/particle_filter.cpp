// Particle filter steps; see particle_filter.hpp for the model. Weights are kept normalised
// (sum 1) between calls; the sensor update works in the log domain to avoid underflow.
#include "localization/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "msgs/laser_scan.hpp"

namespace pp::localization {

namespace {
constexpr int kLutSize = 256;        // coarse distance steps; the last one saturates (>= 1.02 m)
constexpr double kModeRadius = 0.3;  // m
constexpr double kModeAngle = 0.3;   // rad

bool inside(const std::vector<Vec2>& poly, Vec2 p) noexcept {
  bool in = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
      if (p.x < x) in = !in;
    }
  }
  return in;
}
}  // namespace

ParticleFilter::ParticleFilter(const LikelihoodField& field, const LocalizationParams& params,
                               const std::optional<map::Polygon>& start_area)
    : field_(field), params_(params) {
  const size_t m = static_cast<size_t>(params_.max_particles);
  x_.assign(m, 0.0);
  y_.assign(m, 0.0);
  t_.assign(m, 0.0);
  w_.assign(m, 0.0);
  cos_.assign(m, 1.0);
  sin_.assign(m, 0.0);
  nx_.assign(m, 0.0);
  ny_.assign(m, 0.0);
  nt_.assign(m, 0.0);
  nc_.assign(m, 1.0);
  ns_.assign(m, 0.0);
  loglik_.assign(m, 0.0);
  logw_.assign(m, 0.0);
  lut_.assign(kLutSize, 0.0f);
  gbx_.assign(msgs::LaserScan::kMaxBeams, 0.0f);
  gby_.assign(msgs::LaserScan::kMaxBeams, 0.0f);
  size_t table = 1;
  while (table < 2 * m) table <<= 1;
  bin_keys_.assign(table, 0);
  bin_stamps_.assign(table, 0);
  if (start_area && start_area->sides.size() >= 3) {
    start_box_ = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
    for (const Segment& s : start_area->sides) {
      start_polygon_.push_back(s.a);
      start_box_.min_x = std::min(start_box_.min_x, s.a.x);
      start_box_.min_y = std::min(start_box_.min_y, s.a.y);
      start_box_.max_x = std::max(start_box_.max_x, s.a.x);
      start_box_.max_y = std::max(start_box_.max_y, s.a.y);
    }
  }
  set_sigma(params_.sigma_hit_max);
}

void ParticleFilter::set(int i, double x, double y, double theta) noexcept {
  x_[i] = x;
  y_[i] = y;
  t_[i] = theta;
  cos_[i] = std::cos(theta);
  sin_[i] = std::sin(theta);
}

// Wraps a heading that left (-pi, pi] by less than one turn.
inline double wrap_small(double a) noexcept { return a > kPi ? a - 2.0 * kPi : (a <= -kPi ? a + 2.0 * kPi : a); }

Pose2 ParticleFilter::sample_free(Rng& rng) const noexcept {
  const double heading = rng.uniform(-kPi, kPi);
  const auto& cells = field_.free_cells();
  if (cells.empty()) {
    const double w = field_.cols() * field_.resolution(), h = field_.rows() * field_.resolution();
    return {field_.origin_x() + rng.uniform() * w, field_.origin_y() + rng.uniform() * h, heading};
  }
  const Vec2 c = field_.cell_corner(cells[rng.below(cells.size())]);
  const double r = field_.resolution();
  return {c.x + rng.uniform() * r, c.y + rng.uniform() * r, heading};
}

Pose2 ParticleFilter::sample_start(Rng& rng) const noexcept {
  if (start_polygon_.size() < 3) return sample_free(rng);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const Vec2 p{rng.uniform(start_box_.min_x, start_box_.max_x), rng.uniform(start_box_.min_y, start_box_.max_y)};
    if (inside(start_polygon_, p)) return {p.x, p.y, rng.uniform(-kPi, kPi)};
  }
  return sample_free(rng);
}

template <typename Sample>
void ParticleFilter::spread(Sample&& sample) noexcept {
  n_ = params_.max_particles;
  for (int i = 0; i < n_; ++i) {
    const Pose2 p = sample();
    set(i, p.x, p.y, p.theta);
    w_[i] = 1.0 / n_;
    logw_[i] = -std::log(static_cast<double>(n_));
  }
  compute_stats();
}

void ParticleFilter::init_start_area(Rng& rng) noexcept {
  spread([&] { return sample_start(rng); });
}

void ParticleFilter::init_free_space(Rng& rng) noexcept {
  spread([&] { return sample_free(rng); });
}

void ParticleFilter::init_around(const Pose2& pose, double sigma_xy, double sigma_theta, int count, Rng& rng) noexcept {
  n_ = std::clamp(count, params_.min_particles, params_.max_particles);
  for (int i = 0; i < n_; ++i) {
    set(i, pose.x + rng.normal(sigma_xy), pose.y + rng.normal(sigma_xy),
        wrap_angle(pose.theta + rng.normal(sigma_theta)));
    w_[i] = 1.0 / n_;
    logw_[i] = -std::log(static_cast<double>(n_));
  }
  compute_stats();
}

void ParticleFilter::set_particles(const Pose2* poses, int count) noexcept {
  n_ = std::max(1, std::min(count, params_.max_particles));
  for (int i = 0; i < n_; ++i) {
    set(i, poses[i].x, poses[i].y, wrap_angle(poses[i].theta));
    w_[i] = 1.0 / n_;
    logw_[i] = -std::log(static_cast<double>(n_));
  }
  compute_stats();
}

void ParticleFilter::predict(const Pose2& d, bool jitter, Rng& rng) noexcept {
  const double ax = std::fabs(d.x), ay = std::fabs(d.y), at = std::fabs(d.theta);
  const double trans = std::hypot(d.x, d.y);
  const double jxy = jitter ? params_.jitter_xy : 0.0, jt = jitter ? params_.jitter_theta : 0.0;
  const double sx = params_.alpha_xx * ax + params_.alpha_xy * ay + params_.alpha_xt * at + jxy;
  const double sy = params_.alpha_xx * ay + params_.alpha_xy * ax + params_.alpha_xt * at + jxy;
  const double st = params_.alpha_tt * at + params_.alpha_tx * trans + jt;
  for (int i = 0; i < n_; ++i) {
    const double dx = d.x + rng.normal_fast(sx), dy = d.y + rng.normal_fast(sy), dt = d.theta + rng.normal_fast(st);
    const double c = cos_[i], s = sin_[i];
    x_[i] += c * dx - s * dy;
    y_[i] += s * dx + c * dy;
    const double t = std::fabs(dt) < kPi ? wrap_small(t_[i] + dt) : wrap_angle(t_[i] + dt);
    t_[i] = t;
    // Single precision is ample for a particle's heading (1e-7 rad) and twice as fast.
    cos_[i] = std::cos(static_cast<float>(t));
    sin_[i] = std::sin(static_cast<float>(t));
  }
}

void ParticleFilter::set_sigma(double sigma) noexcept {
  if (lut_sigma_ > 0.0 && std::fabs(sigma - lut_sigma_) < 0.05 * lut_sigma_) return;
  lut_sigma_ = sigma;
  const double norm_max = std::log(params_.z_hit + params_.z_rand);
  for (int k = 0; k < kLutSize; ++k) {
    const double d = k * LikelihoodField::kCoarseStepMm * 1e-3;
    lut_[k] = static_cast<float>(std::log(params_.z_hit * std::exp(-0.5 * d * d / (sigma * sigma)) + params_.z_rand) -
                                 norm_max);
  }
}

double ParticleFilter::weigh(const double* bx, const double* by, int count, double sigma) noexcept {
  if (count <= 0 || n_ <= 0) return 0.0;
  count = std::min<int>(count, static_cast<int>(gbx_.size()));
  set_sigma(sigma);
  const float floor_ll = lut_[kLutSize - 1];
  const uint8_t* dist = field_.distance_coarse_data();
  const double ox = field_.origin_x(), oy = field_.origin_y(), inv = 1.0 / field_.resolution();
  const unsigned cols = static_cast<unsigned>(field_.cols()), rows = static_cast<unsigned>(field_.rows());
  const float* lut = lut_.data();
  // Beam end points in grid units, so the inner loop is two affine maps and a look-up.
  for (int b = 0; b < count; ++b) {
    gbx_[b] = static_cast<float>(bx[b] * inv);
    gby_[b] = static_cast<float>(by[b] * inv);
  }
  const float* gx = gbx_.data();
  const float* gy = gby_.data();
  const double kappa = params_.effective_beams / count;
  double best = -std::numeric_limits<double>::infinity();
  double avg = 0.0;
  for (int i = 0; i < n_; ++i) {
    const float c = static_cast<float>(cos_[i]), s = static_cast<float>(sin_[i]);
    const float px = static_cast<float>((x_[i] - ox) * inv), py = static_cast<float>((y_[i] - oy) * inv);
    // Truncation maps (-1, 0) to cell 0: the field's outer ring, in the padding, far from walls.
    const auto term = [&](int b) {
      const unsigned ix = static_cast<unsigned>(static_cast<int>(px + c * gx[b] - s * gy[b]));
      const unsigned iy = static_cast<unsigned>(static_cast<int>(py + s * gx[b] + c * gy[b]));
      return (ix < cols && iy < rows) ? lut[dist[iy * cols + ix]] : floor_ll;
    };
    // Four partial sums: the look-ups are independent, a single accumulator would serialise them.
    float s0 = 0.0f, s1 = 0.0f, s2 = 0.0f, s3 = 0.0f;
    int b = 0;
    for (; b + 4 <= count; b += 4) {
      s0 += term(b);
      s1 += term(b + 1);
      s2 += term(b + 2);
      s3 += term(b + 3);
    }
    for (; b < count; ++b) s0 += term(b);
    const float sum = (s0 + s1) + (s2 + s3);
    avg += w_[i] * static_cast<double>(std::exp(sum / static_cast<float>(count)));
    const double lw = logw_[i] + kappa * sum;
    loglik_[i] = lw;
    best = std::max(best, lw);
  }
  double total = 0.0;
  for (int i = 0; i < n_; ++i) {
    w_[i] = std::exp(loglik_[i] - best);
    total += w_[i];
  }
  const double inv_total = 1.0 / total, log_total = std::log(total);
  for (int i = 0; i < n_; ++i) {
    w_[i] *= inv_total;
    logw_[i] = loglik_[i] - best - log_total;
  }
  return avg;
}

void ParticleFilter::compute_stats() noexcept {
  ParticleStats st;
  if (n_ <= 0) {
    stats_ = st;
    return;
  }
  double sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0, sw2 = 0.0;
  int best = 0;
  for (int i = 0; i < n_; ++i) {
    sx += w_[i] * x_[i];
    sy += w_[i] * y_[i];
    sc += w_[i] * cos_[i];
    ss += w_[i] * sin_[i];
    sw2 += w_[i] * w_[i];
    if (w_[i] > w_[best]) best = i;
  }
  st.mean = {sx, sy, std::atan2(ss, sc)};
  st.neff = sw2 > 0.0 ? 1.0 / sw2 : 0.0;
  const double r = std::min(1.0, std::hypot(sc, ss));
  st.spread_theta = std::sqrt(-2.0 * std::log(std::max(r, 1e-12)));
  double c[9] = {};
  double mw = 0.0, mx = 0.0, my = 0.0, mt = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double e[3] = {x_[i] - st.mean.x, y_[i] - st.mean.y, wrap_small(t_[i] - st.mean.theta)};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) c[a * 3 + b] += w_[i] * e[a] * e[b];
    const double dx = x_[i] - x_[best], dy = y_[i] - y_[best], dt = wrap_small(t_[i] - t_[best]);
    if (dx * dx + dy * dy < kModeRadius * kModeRadius && std::fabs(dt) < kModeAngle) {
      mw += w_[i];
      mx += w_[i] * dx;
      my += w_[i] * dy;
      mt += w_[i] * dt;
    }
  }
  for (int k = 0; k < 9; ++k) st.cov[k] = c[k];
  st.spread_xy = std::sqrt(std::max(0.0, c[0] + c[4]));
  st.mode = {x_[best] + mx / mw, y_[best] + my / mw, wrap_angle(t_[best] + mt / mw)};
  stats_ = st;
}

bool ParticleFilter::insert_bin(double x, double y, double theta) noexcept {
  const int64_t ix = static_cast<int64_t>(std::floor(x / params_.kld_bin_xy)) + (1 << 20);
  const int64_t iy = static_cast<int64_t>(std::floor(y / params_.kld_bin_xy)) + (1 << 20);
  const int64_t it = static_cast<int64_t>(std::floor((theta + kPi) / params_.kld_bin_theta));
  const uint64_t key = (static_cast<uint64_t>(ix & 0x1FFFFF) << 42) | (static_cast<uint64_t>(iy & 0x1FFFFF) << 21) |
                       static_cast<uint64_t>(it & 0x1FFFFF);
  const size_t mask = bin_keys_.size() - 1;
  size_t h = static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & mask;
  while (bin_stamps_[h] == bin_generation_) {
    if (bin_keys_[h] == key) return false;
    h = (h + 1) & mask;
  }
  bin_stamps_[h] = bin_generation_;
  bin_keys_[h] = key;
  return true;
}

double ParticleFilter::kld_bound(int bins, double epsilon, double z) noexcept {
  if (bins <= 1) return 1.0;
  const double k = bins - 1;
  const double a = 2.0 / (9.0 * k);
  const double t = 1.0 - a + std::sqrt(a) * z;
  return k / (2.0 * epsilon) * t * t * t;
}

bool ParticleFilter::resample_if_needed(double inject, Rng& rng) noexcept {
  if (n_ <= 0 || stats_.neff >= params_.resample_neff_ratio * n_) return false;
  // Bins occupied by a systematic draw of max_particles samples from the weighted set: the
  // support of the posterior that the KLD bound sizes the next set for.
  if (++bin_generation_ == 0) {
    std::fill(bin_stamps_.begin(), bin_stamps_.end(), 0u);
    bin_generation_ = 1;
  }
  const int m = params_.max_particles;
  int bins = 0;
  {
    const double step = 1.0 / m;
    double u = rng.uniform() * step, cum = w_[0];
    int i = 0, last = -1;
    for (int k = 0; k < m; ++k, u += step) {
      while (u > cum && i < n_ - 1) cum += w_[++i];
      if (i != last) {
        if (insert_bin(x_[i], y_[i], t_[i])) ++bins;
        last = i;
      }
    }
  }
  const double bound = kld_bound(bins, params_.kld_epsilon, params_.kld_z);
  const int target = static_cast<int>(
      std::clamp(std::ceil(bound), static_cast<double>(params_.min_particles), static_cast<double>(m)));
  const double step = 1.0 / target;
  double u = rng.uniform() * step, cum = w_[0];
  int i = 0;
  for (int k = 0; k < target; ++k, u += step) {
    while (u > cum && i < n_ - 1) cum += w_[++i];
    nx_[k] = x_[i], ny_[k] = y_[i], nt_[k] = t_[i], nc_[k] = cos_[i], ns_[k] = sin_[i];
  }
  if (inject > 0.0) {
    for (int k = 0; k < target; ++k) {
      if (rng.uniform() < inject) {
        const Pose2 p = sample_free(rng);
        nx_[k] = p.x, ny_[k] = p.y, nt_[k] = p.theta, nc_[k] = std::cos(p.theta), ns_[k] = std::sin(p.theta);
      }
    }
  }
  x_.swap(nx_);
  y_.swap(ny_);
  t_.swap(nt_);
  cos_.swap(nc_);
  sin_.swap(ns_);
  n_ = target;
  const double log_uniform = -std::log(static_cast<double>(n_));
  for (int k = 0; k < n_; ++k) {
    w_[k] = 1.0 / n_;
    logw_[k] = log_uniform;
  }
  compute_stats();
  return true;
}

}  // namespace pp::localization
