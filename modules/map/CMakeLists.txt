# map: the course's JSON map format, its derived data (cabinet targets, raster) and the random
# escape-room generators (plain and cluttered rooms).
add_library(picopilot_map STATIC
  map_parse.cpp
  map_derived.cpp
  map_write.cpp
  raster.cpp
  escape_generator.cpp
  cluttered_room.cpp
  wall_loop.cpp)
target_link_libraries(picopilot_map PUBLIC picopilot_core PRIVATE nlohmann_json::nlohmann_json)
