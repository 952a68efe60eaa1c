# map: the known map, in the course's JSON format or as a map_server occupancy grid (YAML + image,
# with a side file for cabinets, doors and the start area), its derived data (cabinet targets,
# raster) and the random escape-room generators (plain and cluttered rooms).
add_library(picopilot_map STATIC
  map_parse.cpp
  map_derived.cpp
  map_write.cpp
  raster.cpp
  occupancy_grid.cpp
  grid_outline.cpp
  grid_load.cpp
  side_file.cpp
  grid_convert.cpp
  grid_write.cpp
  escape_generator.cpp
  cluttered_room.cpp
  wall_loop.cpp)
target_include_directories(picopilot_map PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(picopilot_map PUBLIC picopilot_core
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp ${OpenCV_LIBS})
