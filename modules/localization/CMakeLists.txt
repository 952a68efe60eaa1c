# localization: particle filter on the known map plus scan-to-map refinement (plain C++, no threads).
add_library(picopilot_localization
  likelihood_field.cpp
  particle_filter.cpp
  scan_refiner.cpp
  global_check.cpp
  localizer.cpp)
target_include_directories(picopilot_localization PUBLIC ${PICOPILOT_SOURCE_DIR}/modules)
target_include_directories(picopilot_localization PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(picopilot_localization PUBLIC picopilot_core picopilot_msgs picopilot_map PRIVATE ${OpenCV_LIBS})
target_compile_options(picopilot_localization PRIVATE -O3)
