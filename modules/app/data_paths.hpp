// Where picopilot finds its configuration and maps. The working directory comes first (config/,
// maps/); then an installed executable (<prefix>/bin/picopilot) uses the installed files
// (<prefix>/etc/picopilot, or /etc/picopilot for the prefix /usr, and <prefix>/share/picopilot);
// a binary in its build tree uses the source tree it was built from.
#pragma once

#include <string>

namespace pp::app {

// The folder holding picopilot.yaml and roudi.toml.
std::string config_dir();
// The folder holding maps/ (and maps/scenarios/).
std::string data_dir();

}  // namespace pp::app
