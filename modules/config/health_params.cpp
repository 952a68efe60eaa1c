// Reads the "health" section.
#include "config/health_params.hpp"

namespace pp::config {

void read_section(Node& n, HealthParams& params) { n.number("print_period_s", params.print_period_s, 0.0, 3600.0); }

}  // namespace pp::config
