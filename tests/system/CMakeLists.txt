# End-to-end runs of shipped scenarios in lockstep, on the in-process bus (no RouDi, no lock: ctest
# runs them in parallel).
picopilot_add_test(system_test
  SOURCES system_fixture.cpp drive_test.cpp escape_test.cpp escape_cluttered_test.cpp hospital_test.cpp determinism_test.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/shipped_scenario.cpp
  LIBS picopilot_system picopilot_scenario picopilot_map picopilot_app_config
  END_TO_END)

# Kidnapping recovery (issue 5), its own binary so it can run alone.
picopilot_add_test(system_kidnap_test
  SOURCES system_fixture.cpp kidnap_test.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/shipped_scenario.cpp
  LIBS picopilot_system picopilot_scenario picopilot_map
  END_TO_END)

# No allocation in the pipeline's real-time loops (its own binary: it replaces operator new), in
# real time on the hospital demo for 12 s (the in-process bus: its publish and take are counted too).
picopilot_add_test(system_alloc_test
  SOURCES pipeline_no_allocation_test.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/shipped_scenario.cpp
  LIBS picopilot_system picopilot_scenario picopilot_map
  END_TO_END)
