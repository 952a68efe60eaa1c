# safety: the independent safety monitor (limits, the 5 cm footprint sweep, watchdogs). Plain C++.
add_library(picopilot_safety STATIC
  footprint_sweep.cpp
  frozen_scan.cpp
  miss_window.cpp
  odometry_history.cpp
  safety_monitor.cpp
  safety_params.cpp
  scan_points.cpp)
target_link_libraries(picopilot_safety PUBLIC picopilot_msgs picopilot_core)
