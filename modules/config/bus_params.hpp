// Section "bus": how picopilot reaches iceoryx.
#pragma once

#include <string>

#include "config/config.hpp"

namespace pp::config {

struct BusParams {
  std::string mode = "embedded";  // embedded: RouDi in this process; external: iox-roudi
};

void read_section(Node& n, BusParams& params);

}  // namespace pp::config
