// Gauss-Newton scan-to-map refinement; see scan_refiner.hpp.
#include "localization/scan_refiner.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace pp::localization {

double ScanRefiner::agreement(const Pose2& pose, const double* bx, const double* by, int count) const noexcept {
  if (count <= 0) return 0.0;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  int good = 0;
  for (int i = 0; i < count; ++i) {
    const Vec2 p{pose.x + c * bx[i] - s * by[i], pose.y + s * bx[i] + c * by[i]};
    double d;
    Vec2 q;
    if (field_.exact_distance(p, d, q) && d < params_.agreement_distance) ++good;
  }
  return static_cast<double>(good) / count;
}

RefineResult ScanRefiner::refine(const Pose2& start, const double* bx, const double* by, int count) const noexcept {
  RefineResult out;
  out.pose = start;
  Pose2 pose = start;
  const int iters = params_.refine_iterations;
  const double k = params_.refine_huber;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  int inliers = 0;
  double sq = 0.0;
  // One extra pass after the last step measures the solution (information, inliers, rms).
  for (int it = 0; it <= iters; ++it) {
    const double frac = iters > 1 ? std::min(1.0, static_cast<double>(it) / (iters - 1)) : 1.0;
    const double gate =
        params_.refine_outlier_start + frac * (params_.refine_outlier_end - params_.refine_outlier_start);
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    h.setZero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    inliers = 0;
    sq = 0.0;
    for (int i = 0; i < count; ++i) {
      const double rx = c * bx[i] - s * by[i], ry = s * bx[i] + c * by[i];
      const Vec2 p{pose.x + rx, pose.y + ry};
      double d;
      Vec2 q;
      if (!field_.exact_distance(p, d, q) || d > gate) continue;
      ++inliers;
      sq += d * d;
      if (d < 1e-5) continue;  // on the segment: the normal is undefined and the residual nil
      const double nx = (p.x - q.x) / d, ny = (p.y - q.y) / d;
      const double jt = nx * -ry + ny * rx;
      const double w = d <= k ? 1.0 : k / d;
      const Eigen::Vector3d j(nx, ny, jt);
      h.noalias() += w * j * j.transpose();
      g.noalias() += w * d * j;
    }
    if (it == iters || inliers < 3) break;
    const Eigen::Matrix3d damped = h + 1e-9 * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d step = -damped.ldlt().solve(g);
    if (!step.allFinite()) break;
    pose.x += step.x();
    pose.y += step.y();
    pose.theta = wrap_angle(pose.theta + step.z());
    out.iterations = it + 1;
    if (std::hypot(step.x(), step.y()) < 1e-4 && std::fabs(step.z()) < 1e-4) {
      // Converged: measure once more at the final pose below.
      it = iters - 1;
    }
  }
  out.inliers = inliers;
  out.rms = inliers > 0 ? std::sqrt(sq / inliers) : 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) out.info[a * 3 + b] = h(a, b);
  const double moved = std::hypot(pose.x - start.x, pose.y - start.y);
  // Three constraints at least, and a well-posed system (a corridor alone does not fix x).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(h, Eigen::EigenvaluesOnly);
  const bool posed = inliers >= 10 && eig.eigenvalues()(0) > 1e-3 * eig.eigenvalues()(2);
  out.ok = posed && moved <= params_.refine_max_correction;
  if (out.ok) out.pose = pose;
  out.agreement = agreement(out.pose, bx, by, count);
  return out;
}

}  // namespace pp::localization
