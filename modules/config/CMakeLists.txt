# config: the validating reader of config/picopilot.yaml (yaml-cpp) and the first sections
# (robot limits, threads, bus, health). Each module adds its own section with one read_section().
add_library(picopilot_config STATIC
  base_params.cpp
  bus_params.cpp
  config.cpp
  health_params.cpp
  robot_limits.cpp
  thread_params.cpp)
target_include_directories(picopilot_config PUBLIC ${PICOPILOT_SOURCE_DIR}/modules)
target_link_libraries(picopilot_config PUBLIC picopilot_core PRIVATE yaml-cpp)
