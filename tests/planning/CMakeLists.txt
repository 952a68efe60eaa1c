# Tests for modules/planning: costmap layers and inflation, A* optimality, approach points,
# no-route status, blocked-route replanning and door alternatives.
picopilot_add_test(test_planning
  SOURCES test_costmap.cpp test_global_planner.cpp test_path_check.cpp test_relocalization_watch.cpp
  LIBS picopilot_planning)

# Planning and control together on the shipped hospital map (kinematic loop).
picopilot_add_test(test_navigation
  SOURCES test_navigation.cpp
  LIBS picopilot_planning picopilot_control picopilot_map)
target_include_directories(test_navigation PRIVATE ${PICOPILOT_SOURCE_DIR}/tests/control)
