# Global planning benchmark: cross-map plans on the hospital map at 5 cm (reports p50/p99, never fails).
add_executable(picopilot_bench_planning bench_planning.cpp)
target_link_libraries(picopilot_bench_planning PRIVATE picopilot_planning picopilot_map)
target_compile_definitions(picopilot_bench_planning PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
