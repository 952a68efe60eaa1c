# A configuration with a wrong type, for the command-line test.
robot:
  max_speed: fast
