# bench: the latency and compute-time benchmarks behind picopilot-bench and perf/. Unlike the
# other modules it runs threads and the bus (it measures them); it reports and never fails.
# The localization and control cycles reuse those modules' test worlds (tests/localization,
# tests/control), as their benchmarks always did: so picopilot-bench is a tool of the build tree,
# never installed, and the shipped picopilot links none of this.
add_library(picopilot_bench STATIC
  bus_cases.cpp
  bus_latency.cpp
  bus_pingpong.cpp
  control_cycle.cpp
  cyclictest.cpp
  e2e_latency.cpp
  ros_reflex.cpp
  localization_cycle.cpp
  loop_latency.cpp
  modules.cpp
  planning_cycle.cpp
  plot.cpp
  realtime.cpp
  report.cpp
  safety_cycle.cpp
  samples.cpp
  synthetic_scans.cpp
  ${PICOPILOT_SOURCE_DIR}/tests/localization/sim_fixture.cpp)
target_include_directories(picopilot_bench PRIVATE ${OpenCV_INCLUDE_DIRS}
  ${PICOPILOT_SOURCE_DIR}/tests/localization ${PICOPILOT_SOURCE_DIR}/tests/control)
target_link_libraries(picopilot_bench
  PUBLIC picopilot_rt picopilot_system nlohmann_json::nlohmann_json
  PRIVATE ${OpenCV_LIBS})

add_executable(picopilot-bench bench_main.cpp)
target_link_libraries(picopilot-bench PRIVATE picopilot_bench picopilot_cli picopilot_app_config)
set_target_properties(picopilot-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
