# Safety monitor benchmark: time of one step (and of scan arrival to gated command). Reports only.
add_executable(picopilot_bench_safety bench_safety.cpp)
target_link_libraries(picopilot_bench_safety PRIVATE picopilot_safety)
