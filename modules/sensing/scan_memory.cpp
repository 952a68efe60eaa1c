// Projective free-space check of remembered points against the new scan, the moving test of new
// returns against two older scans, then deduplicated insert.
#include "sensing/scan_memory.hpp"

#include <algorithm>
#include <cmath>

namespace pp::sensing {

namespace {
bool valid_range(const msgs::LaserScan& s, float r) { return std::isfinite(r) && r >= s.range_min && r <= s.range_max; }
}  // namespace

ScanMemory::ScanMemory(const ScanMemoryConfig& config) : config_(config) {
  pts_.resize(config.capacity);
  stamps_.resize(config.capacity);
  moving_.resize(config.capacity);
  if (moving_enabled()) references_.resize(2);
  uint32_t size = 1;
  while (size < 2 * config.capacity) size <<= 1;
  table_.assign(size, -1);
  table_gen_.assign(size, 0);
  mask_ = size - 1;
}

uint32_t ScanMemory::slot_of(Vec2 p) const noexcept {
  const int64_t ix = static_cast<int64_t>(std::floor(p.x / config_.cell));
  const int64_t iy = static_cast<int64_t>(std::floor(p.y / config_.cell));
  return static_cast<uint32_t>((ix * 73856093) ^ (iy * 19349663)) & mask_;
}

uint32_t ScanMemory::moving() const noexcept {
  uint32_t n = 0;
  for (uint32_t i = 0; i < count_; ++i) n += moving_[i];
  return n;
}

bool ScanMemory::seen_through(const Reference& ref, Vec2 p) const noexcept {
  const msgs::LaserScan& s = ref.scan;
  const uint32_t n = std::min<uint32_t>(s.count, msgs::LaserScan::kMaxBeams);
  const Vec2 q = rotate(p - position(ref.pose), -ref.pose.theta);
  const double r = norm(q);
  const double bearing = std::atan2(q.y, q.x);
  const double a_min = s.angle_min, a_max = s.angle_min + (n - 1) * s.angle_increment;
  if (n == 0 || bearing < a_min || bearing > a_max) return false;
  const int b = static_cast<int>(std::lround((bearing - a_min) / s.angle_increment));
  for (int k = std::max(0, b - 1); k <= std::min<int>(n - 1, b + 1); ++k) {
    const float rk = s.ranges[k];
    // NaN or below range_min says nothing; a return short of p (plus the margin) saw p's place or
    // something in front of it.
    if (std::isnan(rk) || rk < s.range_min || (rk <= s.range_max && rk <= r + config_.moving_margin)) return false;
  }
  return true;
}

void ScanMemory::take_reference(const Pose2& pose, const msgs::LaserScan& scan, double now_s) noexcept {
  const Reference& newest = references_[newest_reference_];
  if (newest.valid && now_s - newest.stamp < config_.moving_check_s) return;
  newest_reference_ ^= 1u;
  Reference& r = references_[newest_reference_];
  r.scan = scan;
  r.pose = pose;
  r.stamp = now_s;
  r.valid = true;
}

void ScanMemory::update(const Pose2& pose, const msgs::LaserScan& scan, double now_s) noexcept {
  const uint32_t n = std::min<uint32_t>(scan.count, msgs::LaserScan::kMaxBeams);
  if (n == 0 || !(scan.angle_increment > 0.0)) return;
  const double a_min = scan.angle_min, a_max = scan.angle_min + (n - 1) * scan.angle_increment;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double r2_max = config_.radius * config_.radius;
  // 1. Keep what the scan does not contradict (and is recent and near).
  uint32_t kept = 0;
  for (uint32_t i = 0; i < count_; ++i) {
    const Vec2 p = pts_[i];
    const double dx = p.x - pose.x, dy = p.y - pose.y;
    const double max_age = moving_[i] ? config_.moving_max_age_s : config_.max_age_s;
    if (dx * dx + dy * dy > r2_max || now_s - stamps_[i] > max_age) continue;
    const Vec2 q{c * dx + s * dy, -s * dx + c * dy};  // in the laser's frame
    const double r = norm(q);
    const double bearing = std::atan2(q.y, q.x);
    if (bearing >= a_min && bearing <= a_max) {
      const int b = static_cast<int>(std::lround((bearing - a_min) / scan.angle_increment));
      // The beams around the bearing all reached past the point (or returned nothing): it is gone.
      bool passed = true;
      // NaN says nothing (a faulty reading); a return beyond range or below range_min is "nothing seen".
      for (int k = std::max(0, b - 1); k <= std::min<int>(n - 1, b + 1) && passed; ++k) {
        const float rk = scan.ranges[k];
        if (std::isnan(rk) || (valid_range(scan, rk) && rk <= r + config_.free_margin)) passed = false;
      }
      if (passed) continue;
    }
    pts_[kept] = p;
    stamps_[kept] = stamps_[i];
    moving_[kept] = moving_[i];
    ++kept;
  }
  count_ = kept;
  // 2. Index the survivors, then add the new returns (one point per cell; a new return refreshes).
  if (++gen_ == 0) {
    std::fill(table_gen_.begin(), table_gen_.end(), 0u);
    gen_ = 1;
  }
  auto insert = [&](Vec2 p, double stamp, uint8_t moving) {
    const int64_t ix = static_cast<int64_t>(std::floor(p.x / config_.cell));
    const int64_t iy = static_cast<int64_t>(std::floor(p.y / config_.cell));
    for (uint32_t probe = 0, s = slot_of(p); probe <= mask_; ++probe, s = (s + 1) & mask_) {
      if (table_gen_[s] != gen_) {
        if (count_ >= config_.capacity) return;
        table_gen_[s] = gen_;
        table_[s] = static_cast<int32_t>(count_);
        pts_[count_] = p;
        stamps_[count_] = stamp;
        moving_[count_] = moving;
        ++count_;
        return;
      }
      const Vec2 o = pts_[table_[s]];
      if (static_cast<int64_t>(std::floor(o.x / config_.cell)) == ix &&
          static_cast<int64_t>(std::floor(o.y / config_.cell)) == iy) {
        if (stamp >= stamps_[table_[s]]) {  // the newest observation of the cell
          pts_[table_[s]] = p;
          moving_[table_[s]] = moving;
        }
        stamps_[table_[s]] = std::max(stamps_[table_[s]], stamp);
        return;
      }
    }
  };
  const uint32_t survivors = count_;
  count_ = 0;
  for (uint32_t i = 0; i < survivors; ++i) {
    // Re-insert in place (count_ never overtakes i).
    insert(pts_[i], stamps_[i], moving_[i]);
  }
  for (uint32_t i = 0; i < n; ++i) {
    const float r = scan.ranges[i];
    if (!valid_range(scan, r) || r > config_.radius) continue;
    const double a = pose.theta + scan.angle_min + i * scan.angle_increment;
    const Vec2 p{pose.x + r * std::cos(a), pose.y + r * std::sin(a)};
    bool moving = false;
    for (const Reference& ref : references_) moving = moving || (ref.valid && seen_through(ref, p));
    insert(p, now_s, moving ? 1 : 0);
  }
  if (moving_enabled()) take_reference(pose, scan, now_s);
}

uint32_t ScanMemory::append_blind(const Pose2& pose, const BlindSector& sector, Vec2* out, uint32_t* count,
                                  uint32_t max) const noexcept {
  return append_blind_points(pose, sector, nullptr, 0, pts_.data(), count_, out, count, max);
}

}  // namespace pp::sensing
