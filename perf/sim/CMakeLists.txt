# Simulator benchmark: 60 s simulated of the world alone (reports wall time and per-scan ray
# casting percentiles, never fails). Uses maps/hospital.json when the map loader is built, otherwise
# the built-in hospital-like map.
add_executable(picopilot_bench_sim bench_sim.cpp)
target_link_libraries(picopilot_bench_sim PRIVATE picopilot_sim)
if(TARGET picopilot_map)
  target_link_libraries(picopilot_bench_sim PRIVATE picopilot_map)
  target_compile_definitions(picopilot_bench_sim PRIVATE PICOPILOT_HAVE_MAP_LOADER=1
                             PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
endif()
