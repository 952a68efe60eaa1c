# The safety monitor end to end: drives into walls and every injected fault (issue 4), in lockstep
# and in real time, on the in-process bus (no RouDi, no lock).
picopilot_add_test(fault_test
  SOURCES fault_fixture.cpp drive_test.cpp fault_test.cpp clock_test.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/shipped_scenario.cpp
  LIBS picopilot_system picopilot_scenario picopilot_map
  END_TO_END)
