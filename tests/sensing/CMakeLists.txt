# Tests of modules/sensing: laser and odometry interpretation, line extraction, scan memory.
picopilot_add_test(sensing_test
  SOURCES scan_interpreter_test.cpp odometry_interpreter_test.cpp line_extractor_test.cpp
          front_line_check_test.cpp scan_memory_test.cpp
  LIBS picopilot_sensing)
target_include_directories(sensing_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
