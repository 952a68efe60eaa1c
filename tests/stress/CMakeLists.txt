# Stress tests (issue 7): the hospital mission in real time under stress-ng, and a soak of many
# missions back to back in lockstep. One embedded RouDi per test process; ROUDI keeps them apart
# from the other RouDi tests.
picopilot_add_test(stress_test
  SOURCES stress_support.cpp load_test.cpp soak_test.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/shipped_scenario.cpp
  LIBS picopilot_system picopilot_scenario picopilot_map
  ROUDI)
# The soak counts iceoryx chunks: these stay on the embedded RouDi (tests/support/shipped_scenario.cpp).
target_compile_definitions(stress_test PRIVATE PICOPILOT_TEST_BUS_EMBEDDED)
