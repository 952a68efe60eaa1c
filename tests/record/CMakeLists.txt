# Tests of the run pictures. The pictures they draw stay in this build folder for people to look at.
picopilot_add_test(record_test
  SOURCES recorder_test.cpp map_pictures_test.cpp
  LIBS picopilot_record picopilot_map ${OpenCV_LIBS})
target_include_directories(record_test PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(record_test PRIVATE RECORD_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
