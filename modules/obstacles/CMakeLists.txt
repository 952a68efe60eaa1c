# obstacles: the world model. Scan points the known map does not explain become tracked obstacles
# (static or dynamic); door states come from whether the doorways are occupied.
add_library(picopilot_obstacles
  distance_grid.cpp
  door_monitor.cpp
  clustering.cpp
  obstacle_tracker.cpp
  dynamic_mask.cpp)
target_link_libraries(picopilot_obstacles PUBLIC picopilot_core picopilot_msgs picopilot_sensing picopilot_map)
