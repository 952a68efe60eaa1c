# record: pictures of a run (top-view PNG, MJPG video, live window) drawn with OpenCV.
add_library(picopilot_record STATIC recorder.cpp drawing.cpp scan_to_world.cpp)
target_link_libraries(picopilot_record PUBLIC picopilot_map picopilot_core PRIVATE ${OpenCV_LIBS})
target_include_directories(picopilot_record PRIVATE ${OpenCV_INCLUDE_DIRS})
