# Localization tests: likelihood field, filter steps, refinement, and full runs on a synthetic
# L-shaped room (convergence, accuracy, honesty of the converged flag, kidnapping, doors).
picopilot_add_test(picopilot_localization_tests
  SOURCES sim_fixture.cpp test_field.cpp test_filter.cpp test_refiner.cpp test_localizer.cpp test_scenarios.cpp test_hospital.cpp
  LIBS picopilot_localization picopilot_map)
