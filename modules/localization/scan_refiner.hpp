// Scan-to-map refinement: Gauss-Newton on the exact point-to-segment distances of the beam end
// points (the field supplies each point's nearest segment), with a Huber kernel and a shrinking
// outlier gate so unknown obstacles do not pull the pose. Also measures the scan's agreement
// with the map, the honest half of the convergence judgement.
#pragma once

#include "core/geometry.hpp"
#include "localization/likelihood_field.hpp"
#include "localization/localization_params.hpp"

namespace pp::localization {

struct RefineResult {
  Pose2 pose;       // refined pose (the start pose when !ok)
  bool ok = false;  // enough constraints and a bounded correction
  int iterations = 0;
  double agreement = 0.0;  // fraction of the given points within agreement_distance of the map
  int inliers = 0;         // points within the final outlier gate
  double rms = 0.0;        // m, over the inliers
  double info[9] = {};     // J^T W J at the solution (row-major), information of (x, y, theta)
};

class ScanRefiner {
 public:
  ScanRefiner(const LikelihoodField& field, const LocalizationParams& params) noexcept
      : field_(field), params_(params) {}

  // bx, by: robot-frame beam end points (laser offset applied).
  RefineResult refine(const Pose2& start, const double* bx, const double* by, int count) const noexcept;
  // Fraction of the points within agreement_distance of the map at pose.
  double agreement(const Pose2& pose, const double* bx, const double* by, int count) const noexcept;

 private:
  const LikelihoodField& field_;
  LocalizationParams params_;
};

}  // namespace pp::localization
