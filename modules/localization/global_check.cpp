// The global sweep of the hypothesis check; see global_check.hpp.
#include "localization/global_check.hpp"

#include <algorithm>
#include <cmath>

#include "msgs/laser_scan.hpp"

namespace pp::localization {

namespace {
constexpr int kLutSize = 256;              // coarse distance steps, as the field stores them
constexpr double kSeparationAngle = 0.35;  // rad: candidates closer in heading (and position) are one
constexpr double kMaxGap = 0.5;            // m: the most one step between end points adds to the outline
constexpr int kPoolFactor = 4;             // poses pooled per candidate kept
constexpr double kPolishXy = 0.08;         // m: first step of the hill climb
constexpr double kPolishTheta = 0.04;      // rad
constexpr int kPolishRounds = 4;           // each: 6 neighbours, the step halves when none is better
}  // namespace

GlobalCheck::GlobalCheck(const LikelihoodField& field, const LocalizationParams& params)
    : field_(field), params_(params) {
  const int step = std::max(1, static_cast<int>(std::lround(params_.global_check_step / field_.resolution())));
  for (const int32_t c : field_.free_cells()) {
    const int ix = c % field_.cols(), iy = c / field_.cols();
    if (ix % step != 0 || iy % step != 0) continue;
    px_.push_back(static_cast<float>(ix) + 0.5f);
    py_.push_back(static_cast<float>(iy) + 0.5f);
  }
  headings_ = params_.global_check_headings;
  per_step_ = std::max(1, (headings_ + params_.global_check_scans - 1) / params_.global_check_scans);
  lut_.assign(kLutSize, 0.0f);
  const double sigma = params_.global_check_sigma;
  for (int k = 0; k < kLutSize - 1; ++k) {
    const double d = k * LikelihoodField::kCoarseStepMm * 1e-3;
    lut_[k] = static_cast<float>(std::exp(-0.5 * d * d / (sigma * sigma)));
  }
  lut_[kLutSize - 1] = 0.0f;  // saturated: far from every segment
  const size_t beams = static_cast<size_t>(std::min<int>(params_.global_check_beams, msgs::LaserScan::kMaxBeams));
  gx_.assign(beams, 0.0f);
  gy_.assign(beams, 0.0f);
  sbx_.assign(beams, 0.0);
  sby_.assign(beams, 0.0);
  pool_.assign(static_cast<size_t>(kPoolFactor) * static_cast<size_t>(params_.global_check_candidates), {});
  pool_now_.assign(pool_.size(), {});
  done_.assign(pool_.size(), {});
}

void GlobalCheck::reset() noexcept {
  next_heading_ = 0;
  pool_count_ = 0;
  done_count_ = 0;
}

float GlobalCheck::pool_bar() const noexcept {
  if (pool_count_ < static_cast<int>(pool_.size())) return -1.0f;
  float bar = 2.0f;
  for (int i = 0; i < pool_count_; ++i) bar = std::min(bar, static_cast<float>(pool_[static_cast<size_t>(i)].score));
  return bar;
}

void GlobalCheck::offer(const Pose2& pose, double score, const Pose2& odom) noexcept {
  const double sep2 = params_.global_check_separation * params_.global_check_separation;
  int worst = 0;
  for (int i = 0; i < pool_count_; ++i) {
    const Pose2& q = pool_now_[static_cast<size_t>(i)];
    const double dx = q.x - pose.x, dy = q.y - pose.y;
    if (dx * dx + dy * dy < sep2 && std::fabs(wrap_angle(q.theta - pose.theta)) < kSeparationAngle) {
      if (score > pool_[static_cast<size_t>(i)].score) {
        pool_[static_cast<size_t>(i)] = {compose(pose, inverse(odom)), score};
        pool_now_[static_cast<size_t>(i)] = pose;
      }
      return;
    }
    if (pool_[static_cast<size_t>(i)].score < pool_[static_cast<size_t>(worst)].score) worst = i;
  }
  int slot = pool_count_;
  if (pool_count_ < static_cast<int>(pool_.size())) {
    ++pool_count_;
  } else if (score > pool_[static_cast<size_t>(worst)].score) {
    slot = worst;
  } else {
    return;
  }
  pool_[static_cast<size_t>(slot)] = {compose(pose, inverse(odom)), score};
  pool_now_[static_cast<size_t>(slot)] = pose;
}

int GlobalCheck::pick_beams(const double* bx, const double* by, int count) noexcept {
  // Beams evenly spread along the scan's outline rather than by angle: facing a wall, most beams
  // end on it, and an even angular pick would score little but that wall (which fits anywhere).
  // Jumps between consecutive end points count at most kMaxGap, so one depth edge does not
  // swallow the budget.
  const int nb = std::min<int>(count, static_cast<int>(gx_.size()));
  double length = 0.0;
  for (int i = 1; i < count; ++i) length += std::min(kMaxGap, std::hypot(bx[i] - bx[i - 1], by[i] - by[i - 1]));
  const double spacing = length / nb;
  double along = 0.0, next = 0.5 * spacing;
  int k = 0;
  for (int i = 0; i < count && k < nb; ++i) {
    if (i > 0) along += std::min(kMaxGap, std::hypot(bx[i] - bx[i - 1], by[i] - by[i - 1]));
    if (along >= next) {
      sbx_[static_cast<size_t>(k)] = bx[i];
      sby_[static_cast<size_t>(k)] = by[i];
      ++k;
      next += spacing;
    }
  }
  for (; k < nb; ++k) {  // rounding left the last few out: take them from the end
    sbx_[static_cast<size_t>(k)] = bx[count - 1 - (k % count)];
    sby_[static_cast<size_t>(k)] = by[count - 1 - (k % count)];
  }
  return nb;
}

double GlobalCheck::score_picked(const Pose2& pose, int nb) const noexcept {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const uint8_t* dist = field_.distance_coarse_data();
  double sum = 0.0;
  for (int k = 0; k < nb; ++k) {
    const double bx = sbx_[static_cast<size_t>(k)], by = sby_[static_cast<size_t>(k)];
    const int cell = field_.cell(pose.x + c * bx - s * by, pose.y + s * bx + c * by);
    if (cell >= 0) sum += lut_[dist[cell]];
  }
  return nb > 0 ? sum / nb : 0.0;
}

double GlobalCheck::score(const Pose2& pose, const double* bx, const double* by, int count) noexcept {
  if (count <= 0) return 0.0;
  return score_picked(pose, pick_beams(bx, by, count));
}

void GlobalCheck::finish_sweep(int nb, const Pose2& odom) noexcept {
  // Polish every pooled pose on the current scan (the peak of the true pose is narrower than
  // the lattice), then keep the best distinct ones.
  for (int i = 0; i < pool_count_; ++i) {
    Pose2 p = pool_now_[static_cast<size_t>(i)];
    double best = score_picked(p, nb);
    double sxy = kPolishXy, st = kPolishTheta;
    for (int round = 0; round < kPolishRounds; ++round) {
      bool moved = false;
      const Pose2 steps[6] = {{sxy, 0, 0}, {-sxy, 0, 0}, {0, sxy, 0}, {0, -sxy, 0}, {0, 0, st}, {0, 0, -st}};
      for (const Pose2& d : steps) {
        const Pose2 q{p.x + d.x, p.y + d.y, wrap_angle(p.theta + d.theta)};
        const double v = score_picked(q, nb);
        if (v > best) {
          best = v;
          p = q;
          moved = true;
        }
      }
      if (!moved) {
        sxy *= 0.5;
        st *= 0.5;
      }
    }
    pool_[static_cast<size_t>(i)] = {compose(p, inverse(odom)), best};
    pool_now_[static_cast<size_t>(i)] = p;
  }
  // Best first (insertion sort on indices: the pool is small), dropping poses the polish merged.
  int order[256];
  const int n = std::min(pool_count_, 256);
  for (int i = 0; i < n; ++i) {
    int j = i;
    while (j > 0 && pool_[static_cast<size_t>(order[j - 1])].score < pool_[static_cast<size_t>(i)].score) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = i;
  }
  const double sep2 = params_.global_check_separation * params_.global_check_separation;
  done_count_ = 0;
  for (int r = 0; r < n && done_count_ < params_.global_check_candidates; ++r) {
    const Pose2& p = pool_now_[static_cast<size_t>(order[r])];
    bool duplicate = false;
    for (int k = 0; k < r && !duplicate; ++k) {
      const Pose2& q = pool_now_[static_cast<size_t>(order[k])];
      duplicate = (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) < sep2 &&
                  std::fabs(wrap_angle(p.theta - q.theta)) < kSeparationAngle;
    }
    if (!duplicate) done_[static_cast<size_t>(done_count_++)] = pool_[static_cast<size_t>(order[r])];
  }
  pool_count_ = 0;
  next_heading_ = 0;
}

bool GlobalCheck::step(const double* bx, const double* by, int count, const Pose2& odom) noexcept {
  done_count_ = 0;
  if (count <= 0 || px_.empty()) return false;
  // The pool follows the robot: its poses at this step's odometry.
  for (int i = 0; i < pool_count_; ++i)
    pool_now_[static_cast<size_t>(i)] = compose(pool_[static_cast<size_t>(i)].correction, odom);
  const int nb = pick_beams(bx, by, count);
  const double inv = 1.0 / field_.resolution();
  const double res = field_.resolution();
  const unsigned cols = static_cast<unsigned>(field_.cols()), rows = static_cast<unsigned>(field_.rows());
  const uint8_t* dist = field_.distance_coarse_data();
  const float* lut = lut_.data();
  const float inv_nb = 1.0f / static_cast<float>(nb);
  const int end = std::min(headings_, next_heading_ + per_step_);
  const size_t positions = px_.size();
  for (int h = next_heading_; h < end; ++h) {
    const double theta = -kPi + (h + 0.5) * (2.0 * kPi / headings_);
    const double c = std::cos(theta), s = std::sin(theta);
    for (int k = 0; k < nb; ++k) {
      const double x = sbx_[static_cast<size_t>(k)], y = sby_[static_cast<size_t>(k)];
      gx_[static_cast<size_t>(k)] = static_cast<float>((c * x - s * y) * inv);
      gy_[static_cast<size_t>(k)] = static_cast<float>((s * x + c * y) * inv);
    }
    const float* gx = gx_.data();
    const float* gy = gy_.data();
    float bar = pool_bar();  // a pose must beat the worst pooled one once the pool is full
    for (size_t p = 0; p < positions; ++p) {
      const float x = px_[p], y = py_[p];
      float s0 = 0.0f, s1 = 0.0f;
      int k = 0;
      for (; k + 2 <= nb; k += 2) {
        const unsigned ix0 = static_cast<unsigned>(static_cast<int>(x + gx[k]));
        const unsigned iy0 = static_cast<unsigned>(static_cast<int>(y + gy[k]));
        const unsigned ix1 = static_cast<unsigned>(static_cast<int>(x + gx[k + 1]));
        const unsigned iy1 = static_cast<unsigned>(static_cast<int>(y + gy[k + 1]));
        s0 += (ix0 < cols && iy0 < rows) ? lut[dist[iy0 * cols + ix0]] : 0.0f;
        s1 += (ix1 < cols && iy1 < rows) ? lut[dist[iy1 * cols + ix1]] : 0.0f;
      }
      for (; k < nb; ++k) {
        const unsigned ix = static_cast<unsigned>(static_cast<int>(x + gx[k]));
        const unsigned iy = static_cast<unsigned>(static_cast<int>(y + gy[k]));
        s0 += (ix < cols && iy < rows) ? lut[dist[iy * cols + ix]] : 0.0f;
      }
      const float score = (s0 + s1) * inv_nb;
      if (score <= bar) continue;
      offer({field_.origin_x() + x * res, field_.origin_y() + y * res, theta}, score, odom);
      bar = pool_bar();
    }
  }
  next_heading_ = end;
  if (next_heading_ < headings_) return false;
  finish_sweep(nb, odom);
  return true;
}

}  // namespace pp::localization
