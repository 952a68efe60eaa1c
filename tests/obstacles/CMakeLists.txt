# Tests of modules/obstacles: map explanation, clustering, tracking, static/dynamic, doors.
picopilot_add_test(obstacles_test
  SOURCES obstacle_tracker_test.cpp world_parts_test.cpp hospital_map_test.cpp dynamic_mask_test.cpp
  LIBS picopilot_obstacles)
# The synthetic scan generator is shared with the sensing tests.
target_include_directories(obstacles_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sensing)
