// Maps built in code with known geometry, for tests and benchmarks that must not depend on files:
// a square room and a hospital-like floor (the course's 2020 cabinet positions, a 1.5 m hallway,
// rooms behind 0.8 m door openings, two of them with doors, and some furniture).
#pragma once

#include "map/map.hpp"

namespace pp::sim {

// Walls along x = +-half and y = +-half; no cabinets, doors or start area.
map::Map square_room(double half);

// About 130 segments in x [0, 6.6], y [-3.4, 6.4]; hallway x in [2.8, 4.3]; start area
// x [3.05, 4.05], y [-0.5, 0.5]; door 0 in the gap y [2.8, 3.6] at x = 2.8, door 1 in the gap
// y [-1.6, -0.8] at x = 4.3.
map::Map hospital_like();

}  // namespace pp::sim
