// Frozen-scan detection: real laser noise makes two identical consecutive scans impossible, so a scan
// repeated bit for bit under new stamps means the driver or the sensor is stuck.
#pragma once

#include <cstdint>
#include <vector>

#include "msgs/laser_scan.hpp"

namespace pp::safety {

class FrozenScanDetector {
 public:
  FrozenScanDetector();

  // Feeds a new scan (new stamp); returns how many scans in a row were identical to their predecessor.
  uint32_t update(const msgs::LaserScan& scan) noexcept;
  uint32_t repeats() const noexcept { return repeats_; }

 private:
  std::vector<float> previous_;
  uint32_t previous_count_ = 0;
  bool have_previous_ = false;
  uint32_t repeats_ = 0;
};

}  // namespace pp::safety
