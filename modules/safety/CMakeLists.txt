# safety: the independent safety monitor (limits, the 5 cm footprint sweep in every direction with the
# memory of the blind side, watchdogs). Plain C++.
add_library(picopilot_safety STATIC
  footprint_sweep.cpp
  frozen_scan.cpp
  miss_window.cpp
  odometry_history.cpp
  safety_monitor.cpp
  scan_points.cpp
  seen_space.cpp)
target_link_libraries(picopilot_safety PUBLIC picopilot_msgs picopilot_core picopilot_sensing)
