# Localization tests: likelihood field, filter steps, refinement, and full runs on a synthetic
# L-shaped room (convergence, accuracy, honesty of the converged flag, kidnapping, doors).
picopilot_add_test(localization_test
  SOURCES sim_fixture.cpp field_test.cpp filter_test.cpp refiner_test.cpp localizer_test.cpp scenarios_test.cpp hospital_test.cpp global_check_test.cpp
          ${PICOPILOT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  LIBS picopilot_localization picopilot_map)

# Cross-check on the project's simulator (modules/sim), kept apart so the tests above never
# depend on it.
if(TARGET picopilot_sim AND TARGET picopilot_scenario)
  picopilot_add_test(localization_sim_test
    SOURCES sim_fixture.cpp sim_world_test.cpp
    LIBS picopilot_localization picopilot_map picopilot_sim picopilot_scenario)
endif()
