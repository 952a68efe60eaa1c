# Simulator tests: known-geometry ray casting, base limits and dead-man, odometry drift, objects,
# faults, contact, random start and determinism. Maps are built in code (sim/synthetic_maps.hpp);
# sim_map_tests also run the simulator on the shipped maps and scenarios when their loaders exist.
picopilot_add_test(sim_tests
  SOURCES test_base.cpp test_contact.cpp test_faults.cpp test_objects.cpp test_odometry.cpp
          test_raycast.cpp test_shapes.cpp test_start_determinism.cpp test_door_request.cpp test_kidnap.cpp
  LIBS picopilot_sim)
# Its own binary: it replaces the global operator new to count allocations.
picopilot_add_test(sim_alloc_tests SOURCES test_no_allocation.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/allocation_counter.cpp LIBS picopilot_sim)
if(TARGET picopilot_map)
  picopilot_add_test(sim_map_tests SOURCES test_shipped_maps.cpp LIBS picopilot_sim picopilot_map)
  if(TARGET picopilot_scenario)
    target_link_libraries(sim_map_tests PRIVATE picopilot_scenario)
    target_compile_definitions(sim_map_tests PRIVATE PICOPILOT_HAVE_SCENARIO_LOADER=1)
  endif()
endif()
