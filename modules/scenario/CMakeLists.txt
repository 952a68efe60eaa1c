# scenario: one run's world and mission, read from YAML and checked against its map.
add_library(picopilot_scenario STATIC scenario_parse.cpp scenario_write.cpp)
target_link_libraries(picopilot_scenario PUBLIC picopilot_core picopilot_map PRIVATE yaml-cpp)
