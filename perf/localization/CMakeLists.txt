# Localization update latency (reports p50/p99, never fails). Reuses the tests' synthetic world.
add_executable(picopilot_bench_localization bench_localization.cpp
  ${PICOPILOT_SOURCE_DIR}/tests/localization/sim_fixture.cpp)
target_include_directories(picopilot_bench_localization PRIVATE ${PICOPILOT_SOURCE_DIR}/tests/localization)
target_link_libraries(picopilot_bench_localization PRIVATE picopilot_localization picopilot_map)
target_compile_definitions(picopilot_bench_localization PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
