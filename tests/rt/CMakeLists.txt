# Runtime tests. rt_core_test needs no RouDi; the iceoryx bus tests start one and hold the "roudi"
# lock; rt_inproc_bus_test runs the same behavioural bus and executor tests on the in-process bus
# (no RouDi, no lock) and the in-process backend's own.
picopilot_add_test(rt_core_test
  SOURCES histogram_test.cpp cycle_timer_test.cpp sim_clock_test.cpp lockstep_test.cpp
          realtime_executor_test.cpp log_test.cpp mempool_test.cpp service_notify_test.cpp
          owner_gate_test.cpp latest_value_test.cpp
          ${PICOPILOT_SOURCE_DIR}/tests/support/fake_systemd.cpp
  LIBS picopilot_rt)
picopilot_add_test(rt_bus_test
  SOURCES bus_test.cpp bus_executor_test.cpp
  LIBS picopilot_rt ROUDI)
picopilot_add_test(rt_inproc_bus_test
  SOURCES bus_test.cpp bus_executor_test.cpp inproc_bus_test.cpp
          ${PICOPILOT_SOURCE_DIR}/tests/support/allocation_counter.cpp
  LIBS picopilot_rt)
target_compile_definitions(rt_inproc_bus_test PRIVATE PICOPILOT_TEST_IN_PROCESS)
picopilot_add_test(rt_bus_process_test
  SOURCES bus_process_test.cpp
  LIBS picopilot_rt ROUDI)

# The bus benchmark runs and reports (a smoke test of its behaviour; it asserts no timing).
add_test(NAME rt_bench_bus_smoke
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:picopilot_bench_bus>;--samples;200;--no-realtime;--json;${CMAKE_CURRENT_BINARY_DIR}/bench_bus.json"
                 -DEXPECT_RC=0 "-DEXPECT_REGEX=200 samples.*p50.*p99 .*p99.9.*max.*lost 0"
                 -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${PICOPILOT_SOURCE_DIR}/tests/config/expect_run.cmake)
set_tests_properties(rt_bench_bus_smoke PROPERTIES RESOURCE_LOCK roudi)
