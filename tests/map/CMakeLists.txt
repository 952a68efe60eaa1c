# Tests of the map loader, its derived data, the raster and the escape-room generator.
picopilot_add_test(map_test
  SOURCES map_parse_test.cpp map_derived_test.cpp raster_test.cpp escape_generator_test.cpp
          shipped_maps_test.cpp cluttered_room_test.cpp grid_map_test.cpp
  LIBS picopilot_map)
