// Reads the "base" section.
#include "config/base_params.hpp"

namespace pp::config {

void read_section(Node& n, BaseParams& params) {
  params.kind = n.choice("kind", {"sim", "ros"});
  params.robot = n.text("robot");
}

}  // namespace pp::config
