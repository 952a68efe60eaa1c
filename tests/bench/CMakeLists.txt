# bench tests: the summaries, the cyclictest parser, the JSON and the plots as unit tests; and
# picopilot-bench itself run briefly (bus and loop), checking its exit status, the JSON keys and
# the PNG. Behaviour only: no timing is asserted (benchmarks report, they never fail).
picopilot_add_test(bench_unit_test
  SOURCES samples_test.cpp cyclictest_test.cpp report_test.cpp runners_test.cpp
  LIBS picopilot_bench ${OpenCV_LIBS})

# Starts an embedded RouDi: holds the roudi lock. About a minute (the bus cases at 200 messages).
add_test(NAME bench_cli_smoke
         COMMAND ${CMAKE_COMMAND} -DPICOPILOT_BENCH=$<TARGET_FILE:picopilot-bench>
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/smoke
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.cmake)
set_tests_properties(bench_cli_smoke PROPERTIES RESOURCE_LOCK roudi TIMEOUT 300)
