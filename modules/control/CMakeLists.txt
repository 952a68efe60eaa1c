# control: the local planner (sampled holonomic velocities swept with the rectangular footprint, final
# pose approach), motion limits, and the recovery supervisor. Plain C++, no threads.
add_library(picopilot_control STATIC
  clear_motion.cpp
  footprint.cpp
  local_planner.cpp
  path_tracker.cpp
  recovery_supervisor.cpp
  room_to_turn.cpp
  scan_points.cpp
  twist.cpp
)
target_link_libraries(picopilot_control PUBLIC picopilot_core picopilot_msgs picopilot_sensing)
