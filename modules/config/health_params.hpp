// Section "health": what picopilot prints about its threads while it runs.
#pragma once

#include "config/config.hpp"

namespace pp::config {

struct HealthParams {
  double print_period_s = 1.0;  // a health line this often; 0: only the table at exit
};

void read_section(Node& n, HealthParams& params);

}  // namespace pp::config
