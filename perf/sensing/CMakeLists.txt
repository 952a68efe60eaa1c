# Sensing and world-model latency (reports p50/p99, never fails). Reuses the tests' ray caster.
add_executable(picopilot_bench_sensing bench_sensing.cpp)
target_include_directories(picopilot_bench_sensing PRIVATE ${PICOPILOT_SOURCE_DIR}/tests/sensing)
target_compile_definitions(picopilot_bench_sensing PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
target_link_libraries(picopilot_bench_sensing PRIVATE picopilot_sensing picopilot_obstacles picopilot_map)
