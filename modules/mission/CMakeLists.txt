# mission: the hospital and escape-room decision processes (plain C++, no bus, no threads).
add_library(picopilot_mission
  event_list.cpp
  gap_detector.cpp
  opening_memory.cpp
  free_direction.cpp
  corridor_fit.cpp
  corridor_driver.cpp
  clearance_guard.cpp
  wall_follower.cpp
  escape_mission.cpp
  hospital_mission.cpp)
target_include_directories(picopilot_mission PUBLIC ${PICOPILOT_SOURCE_DIR}/modules)
target_link_libraries(picopilot_mission PUBLIC picopilot_core picopilot_msgs picopilot_map picopilot_sensing)
