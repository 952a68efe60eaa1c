// Compares whole range arrays bytewise (NaN patterns included): a repeat must be exact to count.
#include "safety/frozen_scan.hpp"

#include <algorithm>
#include <cstring>

namespace pp::safety {

FrozenScanDetector::FrozenScanDetector() : previous_(msgs::LaserScan::kMaxBeams) {}

uint32_t FrozenScanDetector::update(const msgs::LaserScan& scan) noexcept {
  const uint32_t count = std::min<uint32_t>(scan.count, msgs::LaserScan::kMaxBeams);
  const bool same = have_previous_ && count == previous_count_ && count > 0 &&
                    std::memcmp(previous_.data(), scan.ranges, count * sizeof(float)) == 0;
  repeats_ = same ? repeats_ + 1 : 0;
  std::memcpy(previous_.data(), scan.ranges, count * sizeof(float));
  previous_count_ = count;
  have_previous_ = true;
  return repeats_;
}

}  // namespace pp::safety
