# One localization update (1000-beam scan), converged and not, on a test room and the hospital.
# Reports, never fails; the measurement is in picopilot_bench (modules/bench).
add_executable(picopilot_bench_localization bench_localization.cpp)
target_link_libraries(picopilot_bench_localization PRIVATE picopilot_bench)
target_compile_definitions(picopilot_bench_localization PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
