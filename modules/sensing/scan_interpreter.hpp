// Laser interpretation: checks a raw scan against the configured sensor, classifies every beam and
// converts the valid ones to robot-frame points. A flagged scan is reported as not good, so the node
// never passes it on as if it were.
#pragma once

#include <cstdint>

#include "core/geometry.hpp"
#include "core/robot.hpp"
#include "msgs/laser_scan.hpp"
#include "sensing/scan_points.hpp"

namespace pp::sensing {

struct ScanParams {
  // The configured sensor (pico-facts.md).
  uint32_t beams = robot::kLaserBeams;
  double angle_min = robot::kLaserAngleMin;
  double angle_increment = robot::kLaserAngleIncrement;
  double range_min = robot::kLaserRangeMin;
  double range_max = robot::kLaserRangeMax;
  Pose2 sensor_pose;                // sensor in the robot frame (PICO: at the base centre)
  double min_valid_fraction = 0.1;  // of the scan's beams
  // Tolerances for metadata to count as matching the configured sensor.
  double angle_tolerance = 1e-4;        // rad, on angle_min and on the last beam's angle
  double increment_tolerance = 1e-6;    // rad
  double range_limit_tolerance = 1e-3;  // m, on range_min and range_max
  // Identical ranges in this many consecutive scans with new stamps flag the scan as frozen;
  // 0 disables the check (for a noise-free simulator with the robot standing still).
  uint32_t frozen_repeats = 1;
};

// Classification by the configured limits: NaN, then +-inf, then below min, then above max.
BeamClass classify_beam(float range, double range_min, double range_max) noexcept;

struct ScanCheck {
  bool good = false;  // no flag raised
  // Flags.
  bool too_few_valid = false;
  bool non_monotonic_stamp = false;  // stamp <= the last accepted stamp
  bool metadata_mismatch = false;    // count, angles or range limits contradict the sensor
  bool frozen = false;               // ranges identical to the previous scan, stamp new
  // Beam counts per class (they add up to `beams`).
  uint32_t beams = 0;
  uint32_t valid = 0;
  uint32_t below_min = 0;
  uint32_t above_max = 0;
  uint32_t nan = 0;
  uint32_t inf = 0;
};

struct ScanCounters {
  uint64_t scans = 0;
  uint64_t flagged = 0;  // scans with at least one flag
  uint64_t too_few_valid = 0;
  uint64_t non_monotonic_stamp = 0;
  uint64_t metadata_mismatch = 0;
  uint64_t frozen = 0;
};

class ScanInterpreter {
 public:
  explicit ScanInterpreter(const ScanParams& params = {}) noexcept;

  // Fills `out` with the valid beams (even for a flagged scan, so a caller may still look) and
  // returns the classification and flags. Geometry uses the scan's own angle metadata.
  ScanCheck interpret(const msgs::LaserScan& in, ScanPoints& out) noexcept;

  const ScanCounters& counters() const noexcept { return counters_; }
  const ScanParams& params() const noexcept { return params_; }
  // Forgets the previous scan (stamp and ranges), e.g. after a simulator restart.
  void reset() noexcept;

 private:
  bool metadata_matches(const msgs::LaserScan& in) const noexcept;

  ScanParams params_;
  ScanCounters counters_;
  bool have_previous_ = false;
  int64_t last_stamp_ns_ = 0;
  uint32_t previous_count_ = 0;
  uint32_t identical_run_ = 0;
  float previous_ranges_[msgs::LaserScan::kMaxBeams] = {};
  // Beam directions of the configured sensor, so a matching scan needs no trigonometry.
  double cos_[msgs::LaserScan::kMaxBeams] = {};
  double sin_[msgs::LaserScan::kMaxBeams] = {};
};

}  // namespace pp::sensing
