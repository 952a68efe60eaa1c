// Between picopilot's bus messages and the emc framework's structs, with no bus and no threads so
// that the mapping can be tested on its own: what an emc program reads is exactly what the
// simulated sensor produced.
#pragma once

#include <cstdint>
#include <string>

#include "emc/data.h"
#include "emc/odom.h"
#include "msgs/base_command.hpp"
#include "msgs/laser_scan.hpp"
#include "msgs/mission_event.hpp"
#include "msgs/odometry.hpp"

namespace pp::emc {

// Seconds for a bus stamp (nanoseconds on CLOCK_MONOTONIC in a real-time run).
inline double stamp_seconds(int64_t stamp_ns) noexcept { return static_cast<double>(stamp_ns) * 1e-9; }

// Every range as sent, "no return" values included; angle_max is the last beam's angle. Allocates
// only while `out.ranges` grows.
void to_laser_data(const msgs::LaserScan& scan, ::emc::LaserData& out);
void to_odometry_data(const msgs::Odometry& odom, ::emc::OdometryData& out) noexcept;
void to_control_effort(const msgs::BaseCommand& command, ::emc::ControlEffort& out) noexcept;

// The cabinet a sentence names: the whole number after the word "cabinet" (any case, optional
// spaces or '#'), e.g. "I arrived at cabinet 4" -> 4; -1 when no "cabinet" is followed by one.
int cabinet_named(const std::string& text) noexcept;

// The announcement event for `text`: cabinet from cabinet_named, the text cut to what the event
// holds (127 bytes).
msgs::MissionEvent announcement(const std::string& text, int64_t stamp_ns) noexcept;

}  // namespace pp::emc
