// Laser interpretation (see scan_interpreter.hpp): beam classification, flags and polar to Cartesian.
#include "sensing/scan_interpreter.hpp"

#include <cmath>
#include <cstring>

namespace pp::sensing {

BeamClass classify_beam(float range, double range_min, double range_max) noexcept {
  if (std::isnan(range)) return BeamClass::kNan;
  if (std::isinf(range)) return BeamClass::kInf;
  if (range < range_min) return BeamClass::kBelowMin;
  if (range > range_max) return BeamClass::kAboveMax;
  return BeamClass::kValid;
}

ScanInterpreter::ScanInterpreter(const ScanParams& params) noexcept : params_(params) {
  for (uint32_t i = 0; i < msgs::LaserScan::kMaxBeams; ++i) {
    const double angle = params_.angle_min + i * params_.angle_increment;
    cos_[i] = std::cos(angle);
    sin_[i] = std::sin(angle);
  }
}

void ScanInterpreter::reset() noexcept {
  have_previous_ = false;
  last_stamp_ns_ = 0;
  previous_count_ = 0;
  identical_run_ = 0;
}

bool ScanInterpreter::metadata_matches(const msgs::LaserScan& in) const noexcept {
  if (in.count != params_.beams || in.count == 0 || in.count > msgs::LaserScan::kMaxBeams) return false;
  if (!std::isfinite(in.angle_min) || !std::isfinite(in.angle_increment)) return false;
  if (std::fabs(in.angle_min - params_.angle_min) > params_.angle_tolerance) return false;
  if (std::fabs(in.angle_increment - params_.angle_increment) > params_.increment_tolerance) return false;
  // The increment tolerance alone lets the last beam drift by count * tolerance.
  const double last = in.angle_min + (in.count - 1) * in.angle_increment;
  const double expected_last = params_.angle_min + (params_.beams - 1) * params_.angle_increment;
  if (std::fabs(last - expected_last) > params_.angle_tolerance) return false;
  if (!(std::fabs(static_cast<double>(in.range_min) - params_.range_min) <= params_.range_limit_tolerance))
    return false;
  if (!(std::fabs(static_cast<double>(in.range_max) - params_.range_max) <= params_.range_limit_tolerance))
    return false;
  return true;
}

ScanCheck ScanInterpreter::interpret(const msgs::LaserScan& in, ScanPoints& out) noexcept {
  ScanCheck check;
  check.metadata_mismatch = !metadata_matches(in);

  const uint32_t beams = in.count < msgs::LaserScan::kMaxBeams ? in.count : msgs::LaserScan::kMaxBeams;
  const bool angles_finite = std::isfinite(in.angle_min) && std::isfinite(in.angle_increment);
  const bool configured_angles = std::fabs(in.angle_min - params_.angle_min) < 1e-12 &&
                                 std::fabs(in.angle_increment - params_.angle_increment) < 1e-15;
  out.stamp_ns = in.header.stamp_ns;
  out.beams = beams;
  out.count = 0;
  check.beams = beams;
  const Pose2& sensor = params_.sensor_pose;
  const double sensor_c = std::cos(sensor.theta), sensor_s = std::sin(sensor.theta);
  for (uint32_t i = 0; i < beams; ++i) {
    const float r = in.ranges[i];
    const BeamClass cls = classify_beam(r, params_.range_min, params_.range_max);
    out.beam_class[i] = cls;
    switch (cls) {
      case BeamClass::kValid:
        ++check.valid;
        break;
      case BeamClass::kBelowMin:
        ++check.below_min;
        break;
      case BeamClass::kAboveMax:
        ++check.above_max;
        break;
      case BeamClass::kNan:
        ++check.nan;
        break;
      case BeamClass::kInf:
        ++check.inf;
        break;
    }
    if (cls != BeamClass::kValid || !angles_finite) continue;
    const double angle = in.angle_min + i * in.angle_increment;
    const double c = configured_angles ? cos_[i] : std::cos(angle);
    const double s = configured_angles ? sin_[i] : std::sin(angle);
    ScanPoint& p = out.items[out.count++];
    p.range = r;
    p.angle = angle;
    p.beam = i;
    const double x = r * c, y = r * s;
    p.p = {sensor.x + sensor_c * x - sensor_s * y, sensor.y + sensor_s * x + sensor_c * y};
  }

  const double needed = params_.min_valid_fraction * static_cast<double>(beams);
  check.too_few_valid = beams == 0 || static_cast<double>(check.valid) < needed;

  if (have_previous_ && in.header.stamp_ns <= last_stamp_ns_) {
    check.non_monotonic_stamp = true;  // previous stamp and ranges stay the reference
  } else {
    const bool identical = have_previous_ && previous_count_ == beams &&
                           std::memcmp(previous_ranges_, in.ranges, beams * sizeof(float)) == 0;
    identical_run_ = identical ? identical_run_ + 1 : 0;
    check.frozen = params_.frozen_repeats > 0 && identical_run_ >= params_.frozen_repeats;
    have_previous_ = true;
    last_stamp_ns_ = in.header.stamp_ns;
    previous_count_ = beams;
    std::memcpy(previous_ranges_, in.ranges, beams * sizeof(float));
  }

  check.good = !(check.too_few_valid || check.non_monotonic_stamp || check.metadata_mismatch || check.frozen);
  ++counters_.scans;
  if (!check.good) ++counters_.flagged;
  if (check.too_few_valid) ++counters_.too_few_valid;
  if (check.non_monotonic_stamp) ++counters_.non_monotonic_stamp;
  if (check.metadata_mismatch) ++counters_.metadata_mismatch;
  if (check.frozen) ++counters_.frozen;
  return check;
}

}  // namespace pp::sensing
