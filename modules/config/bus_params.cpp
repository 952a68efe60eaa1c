// Reads the "bus" section.
#include "config/bus_params.hpp"

namespace pp::config {

void read_section(Node& n, BusParams& params) { params.mode = n.choice("mode", {"embedded", "external"}); }

}  // namespace pp::config
