# Localization tests: likelihood field, filter steps, refinement, and full runs on a synthetic
# L-shaped room (convergence, accuracy, honesty of the converged flag, kidnapping, doors).
picopilot_add_test(picopilot_localization_tests
  SOURCES sim_fixture.cpp test_field.cpp test_filter.cpp test_refiner.cpp test_localizer.cpp test_scenarios.cpp test_hospital.cpp test_global_check.cpp
          ${PICOPILOT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  LIBS picopilot_localization picopilot_map)

# Cross-check on the project's simulator (modules/sim), kept apart so the tests above never
# depend on it.
if(TARGET picopilot_sim AND TARGET picopilot_scenario)
  picopilot_add_test(picopilot_localization_sim_tests
    SOURCES sim_fixture.cpp test_sim_world.cpp
    LIBS picopilot_localization picopilot_map picopilot_sim picopilot_scenario)
endif()
