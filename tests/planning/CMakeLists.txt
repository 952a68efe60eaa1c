# Tests for modules/planning: costmap layers and inflation, A* optimality, approach points,
# no-route status, blocked-route replanning and door alternatives.
picopilot_add_test(planning_test
  SOURCES costmap_test.cpp global_planner_test.cpp path_check_test.cpp relocalization_watch_test.cpp
  LIBS picopilot_planning)

# Planning and control together on the shipped hospital map (kinematic loop).
picopilot_add_test(planning_navigation_test
  SOURCES navigation_test.cpp
  LIBS picopilot_planning picopilot_control picopilot_map)
target_include_directories(planning_navigation_test PRIVATE ${PICOPILOT_SOURCE_DIR}/tests/control)
