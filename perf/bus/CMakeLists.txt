# One-way bus latency of a LaserScan over iceoryx between two threads (reports, never fails).
# The measurement lives in picopilot_bench (modules/bench), shared with `picopilot-bench bus`.
add_executable(picopilot_bench_bus bench_bus.cpp)
target_link_libraries(picopilot_bench_bus PRIVATE picopilot_bench)
