# Safety monitor tests. The allocation test overrides operator new, so it is its own executable.
picopilot_add_test(safety_geometry_test SOURCES footprint_sweep_test.cpp LIBS picopilot_safety)
picopilot_add_test(safety_test
  SOURCES safety_limits_test.cpp safety_stop_test.cpp safety_watchdogs_test.cpp safety_parts_test.cpp
          safety_blind_side_test.cpp
  LIBS picopilot_safety)
picopilot_add_test(safety_alloc_test SOURCES safety_no_allocation_test.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/allocation_counter.cpp LIBS picopilot_safety)
# The randomized property test (1000 teleop runs in random rooms), in four parts ctest can run side by side.
picopilot_add_test(safety_property_test SOURCES safety_property_test.cpp LIBS picopilot_safety)
