# The safety monitor's cycle with 1000-beam scans: step() and scan arrival to gated command, four
# scenes. Reports, never fails; the measurement is in picopilot_bench (modules/bench).
add_executable(picopilot_bench_safety bench_safety.cpp)
target_link_libraries(picopilot_bench_safety PRIVATE picopilot_bench)
target_compile_definitions(picopilot_bench_safety PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
