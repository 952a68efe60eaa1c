# sim: the built-in PICO world (base, laser, odometry, doors, boxes, actors, people, faults) as
# plain C++ stepped by simulated time; the bus nodes around it live elsewhere.
# Uses map.hpp and scenario.hpp as data contracts only (no link dependency on their loaders).
add_library(picopilot_sim STATIC
  base_model.cpp
  map_builder.cpp
  moving_objects.cpp
  rng.cpp
  segment_grid.cpp
  shapes.cpp
  synthetic_maps.cpp
  world.cpp)
target_link_libraries(picopilot_sim PUBLIC picopilot_core picopilot_msgs)
