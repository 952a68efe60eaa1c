# Referee tests: verdicts on crafted trajectories and the report JSON; the *with_world* cases drive
# the simulator and the referee together (collision run, open-space run, determinism).
# referee_map_test check the referee's visit geometry against the map loader's on hospital.json.
picopilot_add_test(referee_test
  SOURCES referee_test.cpp with_world_test.cpp
  LIBS picopilot_referee picopilot_sim picopilot_nodes nlohmann_json::nlohmann_json)
if(TARGET picopilot_map)
  picopilot_add_test(referee_map_test SOURCES map_targets_test.cpp LIBS picopilot_referee picopilot_sim picopilot_map)
endif()
