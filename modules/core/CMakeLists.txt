# core: small value types every module shares (geometry, results, the robot's fixed facts).
add_library(picopilot_core INTERFACE)
target_include_directories(picopilot_core INTERFACE ${PICOPILOT_SOURCE_DIR}/modules)
target_link_libraries(picopilot_core INTERFACE Eigen3::Eigen)
