# Local planner cycle-time benchmark (reports p50/p99, never fails). Reuses the tests' kinematic world.
add_executable(picopilot_bench_control bench_control.cpp)
target_include_directories(picopilot_bench_control PRIVATE ${PICOPILOT_SOURCE_DIR}/tests/control)
target_link_libraries(picopilot_bench_control PRIVATE picopilot_control)
