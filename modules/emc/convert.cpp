// The message mapping of the emc compatibility library.
#include "emc/convert.hpp"

#include <cctype>

namespace pp::emc {

void to_laser_data(const msgs::LaserScan& scan, ::emc::LaserData& out) {
  const uint32_t n = scan.count <= msgs::LaserScan::kMaxBeams ? scan.count : msgs::LaserScan::kMaxBeams;
  out.range_min = scan.range_min;
  out.range_max = scan.range_max;
  out.angle_min = scan.angle_min;
  out.angle_increment = scan.angle_increment;
  out.angle_max = n > 0 ? scan.angle_min + static_cast<double>(n - 1) * scan.angle_increment : scan.angle_min;
  out.timestamp = stamp_seconds(scan.header.stamp_ns);
  out.ranges.assign(scan.ranges, scan.ranges + n);
}

void to_odometry_data(const msgs::Odometry& odom, ::emc::OdometryData& out) noexcept {
  out.x = odom.x;
  out.y = odom.y;
  out.a = odom.theta;
  out.timestamp = stamp_seconds(odom.header.stamp_ns);
}

void to_control_effort(const msgs::BaseCommand& command, ::emc::ControlEffort& out) noexcept {
  out.x = command.vx;
  out.y = command.vy;
  out.th = command.w;
  out.timestamp = stamp_seconds(command.header.stamp_ns);
}

int cabinet_named(const std::string& text) noexcept {
  static const char kWord[] = "cabinet";
  const std::size_t word = sizeof(kWord) - 1;
  for (std::size_t i = 0; i + word <= text.size(); ++i) {
    std::size_t k = 0;
    while (k < word && std::tolower(static_cast<unsigned char>(text[i + k])) == kWord[k]) ++k;
    if (k < word) continue;
    std::size_t j = i + word;
    while (j < text.size() && (text[j] == ' ' || text[j] == '#')) ++j;
    long value = 0;
    std::size_t digits = 0;
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])) && digits < 9) {
      value = value * 10 + (text[j] - '0');
      ++j;
      ++digits;
    }
    if (digits > 0) return static_cast<int>(value);
  }
  return -1;
}

msgs::MissionEvent announcement(const std::string& text, int64_t stamp_ns) noexcept {
  msgs::MissionEvent e{};
  e.header.stamp_ns = stamp_ns;
  e.kind = msgs::MissionEventKind::announcement;
  e.cabinet = cabinet_named(text);
  msgs::copy_text(e.text, text.c_str());
  return e;
}

}  // namespace pp::emc
