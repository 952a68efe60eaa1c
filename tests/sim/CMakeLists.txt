# Simulator tests: known-geometry ray casting, base limits and dead-man, odometry drift, objects,
# faults, contact, random start and determinism. Maps are built in code (sim/synthetic_maps.hpp);
# sim_map_test also run the simulator on the shipped maps and scenarios when their loaders exist.
picopilot_add_test(sim_test
  SOURCES base_test.cpp contact_test.cpp faults_test.cpp objects_test.cpp odometry_test.cpp
          raycast_test.cpp shapes_test.cpp start_determinism_test.cpp door_request_test.cpp kidnap_test.cpp
  LIBS picopilot_sim)
# Its own binary: it replaces the global operator new to count allocations.
picopilot_add_test(sim_alloc_test SOURCES no_allocation_test.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/allocation_counter.cpp LIBS picopilot_sim)
if(TARGET picopilot_map)
  picopilot_add_test(sim_map_test SOURCES shipped_maps_test.cpp LIBS picopilot_sim picopilot_map)
  if(TARGET picopilot_scenario)
    target_link_libraries(sim_map_test PRIVATE picopilot_scenario)
    target_compile_definitions(sim_map_test PRIVATE PICOPILOT_HAVE_SCENARIO_LOADER=1)
  endif()
endif()
