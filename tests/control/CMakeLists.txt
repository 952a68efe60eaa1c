# Tests for modules/control: motion limits, stopping before obstacles, path following, final pose
# approach, dynamic-object speed cap, recovery escalation and the idle guard.
picopilot_add_test(test_control
  SOURCES test_local_planner.cpp test_recovery.cpp
  LIBS picopilot_control)
target_include_directories(test_control PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
