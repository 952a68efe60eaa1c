# Configuration reader tests, and (below) the picopilot command line: help texts and exit codes.
picopilot_add_test(config_test SOURCES config_test.cpp LIBS picopilot_config)
