# sensing: per-sample interpretation of the laser and the wheel odometry, line extraction, and the
# memory of what the laser saw (for the blind sector behind the robot).
# Plain C++ called by the sensing node once per sample; no threads, no allocation per call.
add_library(picopilot_sensing
  scan_interpreter.cpp
  odometry_interpreter.cpp
  line_fit.cpp
  line_extractor.cpp
  front_line_check.cpp
  scan_memory.cpp
  blind_points.cpp)
target_link_libraries(picopilot_sensing PUBLIC picopilot_core picopilot_msgs)
