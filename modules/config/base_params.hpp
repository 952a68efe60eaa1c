// Section "base": what the controller drives. sim: the built-in simulator (the scenario's world);
// ros: the robot over ROS 1, described by a robot profile (config/robots/*.yaml).
#pragma once

#include <string>

#include "config/config.hpp"

namespace pp::config {

struct BaseParams {
  std::string kind = "sim";
  std::string robot = "robots/pico.yaml";  // relative to the configuration file's folder
};

void read_section(Node& n, BaseParams& params);

}  // namespace pp::config
