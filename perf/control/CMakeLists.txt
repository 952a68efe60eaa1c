# One local planner cycle in closed loop, and in a corridor 8 cm wider than the body. Reports,
# never fails; the measurement is in picopilot_bench (modules/bench).
add_executable(picopilot_bench_control bench_control.cpp)
target_link_libraries(picopilot_bench_control PRIVATE picopilot_bench)
target_compile_definitions(picopilot_bench_control PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
