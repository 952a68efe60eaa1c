# Referee tests: verdicts on crafted trajectories and the report JSON; sim_referee_* drive the
# simulator and the referee together (collision run, open-space run, determinism).
picopilot_add_test(referee_tests
  SOURCES test_referee.cpp test_with_world.cpp
  LIBS picopilot_referee picopilot_sim nlohmann_json::nlohmann_json)
