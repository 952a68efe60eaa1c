# Tests of the scenario loader and writer.
picopilot_add_test(scenario_test
  SOURCES scenario_test.cpp
  LIBS picopilot_scenario picopilot_map)
target_compile_definitions(scenario_test PRIVATE SCENARIO_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
