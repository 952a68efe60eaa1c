# Tests for modules/planning: costmap layers and inflation, A* optimality, approach points,
# no-route status, blocked-route replanning and door alternatives.
picopilot_add_test(test_planning
  SOURCES test_costmap.cpp test_global_planner.cpp test_path_check.cpp
  LIBS picopilot_planning)
