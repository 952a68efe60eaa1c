// How each module's parameters are read from config/picopilot.yaml: one read_section per module
// parameter type, found by the config reader through argument-dependent lookup.
#pragma once

#include "config/config.hpp"
#include "localization/localization_params.hpp"
#include "mission/escape_mission.hpp"
#include "safety/safety_params.hpp"
#include "sim/params.hpp"

namespace pp::safety {
void read_section(config::Node& n, SafetyParams& p);
}
namespace pp::sim {
void read_section(config::Node& n, SimParams& p);
}
namespace pp::localization {
void read_section(config::Node& n, LocalizationParams& p);
}
namespace pp::mission {
void read_section(config::Node& n, EscapeConfig& p);
}
