# map: the course's JSON map format, its derived data (cabinet targets, raster) and the random
# escape-room generator.
add_library(picopilot_map STATIC
  map_parse.cpp
  map_derived.cpp
  map_write.cpp
  raster.cpp
  escape_generator.cpp)
target_link_libraries(picopilot_map PUBLIC picopilot_core PRIVATE nlohmann_json::nlohmann_json)
