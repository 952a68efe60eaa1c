# Safety monitor tests. The allocation test overrides operator new, so it is its own executable.
picopilot_add_test(picopilot_safety_geometry_tests SOURCES test_footprint_sweep.cpp LIBS picopilot_safety)
picopilot_add_test(picopilot_safety_tests
  SOURCES test_safety_limits.cpp test_safety_stop.cpp test_safety_watchdogs.cpp test_safety_parts.cpp
          test_safety_blind_side.cpp
  LIBS picopilot_safety)
picopilot_add_test(picopilot_safety_alloc_tests SOURCES test_safety_no_allocation.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/allocation_counter.cpp LIBS picopilot_safety)
# The randomized property test (1000 teleop runs in random rooms), in four parts ctest can run side by side.
picopilot_add_test(picopilot_safety_property_tests SOURCES test_safety_property.cpp LIBS picopilot_safety)
