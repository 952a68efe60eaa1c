# Simulator tests: known-geometry ray casting, base limits and dead-man, odometry drift, objects,
# faults, contact, random start and determinism. Maps are built in code (sim/synthetic_maps.hpp).
picopilot_add_test(sim_tests
  SOURCES test_base.cpp test_contact.cpp test_faults.cpp test_objects.cpp test_odometry.cpp
          test_raycast.cpp test_shapes.cpp test_start_determinism.cpp
  LIBS picopilot_sim)
