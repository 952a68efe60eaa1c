# The sweep of bad inputs (issue 15): malformed maps, scenarios and configurations, each written to
# a temporary folder and given to the loaders, which must refuse it naming the file and the key
# (the command line turns such an Error into exit status 2; tests/config has its CLI cases).
picopilot_add_test(bad_input_test
  SOURCES bad_maps_test.cpp bad_grid_maps_test.cpp bad_scenarios_test.cpp bad_config_test.cpp bad_files.cpp
  LIBS picopilot_scenario picopilot_map picopilot_sim picopilot_app_config)
