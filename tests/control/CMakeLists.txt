# Tests for modules/control: motion limits, stopping before obstacles, path following, final pose
# approach, dynamic-object speed cap, recovery escalation and the idle guard.
picopilot_add_test(control_test
  SOURCES local_planner_test.cpp recovery_test.cpp room_to_turn_test.cpp
  LIBS picopilot_control)
target_include_directories(control_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
