# nodes: the thin bindings of each module to its bus topics and its rt task. Modules know nothing
# of iceoryx or threads; everything that does lives here or in rt/.
add_library(picopilot_nodes STATIC
  control_node.cpp
  escape_node.cpp
  hospital_node.cpp
  localization_node.cpp
  obstacle_node.cpp
  planning_node.cpp
  safety_node.cpp
  sensing_node.cpp
  sim_node.cpp
  teleop_node.cpp)
target_link_libraries(picopilot_nodes PUBLIC
  picopilot_rt picopilot_sim picopilot_referee picopilot_record picopilot_sensing
  picopilot_localization picopilot_obstacles picopilot_safety picopilot_map picopilot_scenario picopilot_mission picopilot_planning picopilot_control)
