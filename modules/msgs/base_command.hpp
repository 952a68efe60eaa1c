// A velocity command for the holonomic base, robot frame (x forward, y left, w counter-clockwise).
// Used twice: as the controller's request to the safety monitor (topic control/cmd_request) and as
// the safety monitor's gated output, the only command the base obeys (topic base/cmd).
#pragma once

#include "msgs/header.hpp"

namespace pp::msgs {

enum class CommandSource : uint8_t { none, control, recovery, mission, teleop, emc, safety };

struct BaseCommand {
  Header header;
  double vx = 0.0;  // m/s
  double vy = 0.0;  // m/s
  double w = 0.0;   // rad/s
  CommandSource source = CommandSource::none;
};

}  // namespace pp::msgs
