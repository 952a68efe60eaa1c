# system: composes the nodes into a run (lockstep or real time) and returns the referee's report.
add_library(picopilot_system STATIC graph.cpp run_watch.cpp system.cpp)
target_link_libraries(picopilot_system PUBLIC picopilot_nodes picopilot_ros_link)
