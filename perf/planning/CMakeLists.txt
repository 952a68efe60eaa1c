# Cross-map global plans on the hospital map at 5 cm, costmap update and marking. Reports, never
# fails; the measurement is in picopilot_bench (modules/bench).
add_executable(picopilot_bench_planning bench_planning.cpp)
target_link_libraries(picopilot_bench_planning PRIVATE picopilot_bench)
target_compile_definitions(picopilot_bench_planning PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
