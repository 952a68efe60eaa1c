# Mission tests: hospital state machine, gap detection, corridor following, escape closed loops.
picopilot_add_test(mission_test
  SOURCES mini_world.cpp gap_detector_test.cpp corridor_driver_test.cpp escape_closed_loop_test.cpp
          opening_memory_test.cpp free_direction_test.cpp
          hospital_mission_test.cpp wall_follower_test.cpp
  LIBS picopilot_mission picopilot_sensing picopilot_map)
# Its own binary: it replaces the global operator new to count allocations inside step().
picopilot_add_test(mission_alloc_test
  SOURCES mini_world.cpp no_allocation_test.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  LIBS picopilot_mission picopilot_sensing picopilot_map)
