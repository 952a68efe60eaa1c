# planning: the costmap (static, door and obstacle layers, inflation) and the global planner
# (cost-aware A*, smoothing, goal-region approach points, path checks). Plain C++, no threads.
add_library(picopilot_planning STATIC
  costmap.cpp
  distance_transform.cpp
  global_planner.cpp
  path_check.cpp
  relocalization_watch.cpp
  route_block.cpp
  path_smoother.cpp
)
target_link_libraries(picopilot_planning PUBLIC picopilot_core picopilot_msgs)
