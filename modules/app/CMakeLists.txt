# app: the picopilot executable. Each subcommand lives in its own *_command.cpp and registers
# itself (cli.hpp); files matching that pattern are picked up here without editing this list.
# picopilot_app_config (the whole configuration) is a library so tests can load the real file.
add_library(picopilot_app_config STATIC app_config.cpp config_sections.cpp data_paths.cpp)
target_link_libraries(picopilot_app_config PUBLIC picopilot_config picopilot_rt picopilot_system)
target_compile_definitions(picopilot_app_config PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}"
                           PICOPILOT_BUILD_DIR="${CMAKE_BINARY_DIR}")

# picopilot_cli (the parser and help, and what the run commands share) is shared with
# picopilot-bench (modules/bench).
add_library(picopilot_cli STATIC cli.cpp run_common.cpp signals.cpp)
target_link_libraries(picopilot_cli PUBLIC picopilot_app_config)

file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
add_executable(picopilot main.cpp demo_tasks.cpp ${command_sources})
target_link_libraries(picopilot PRIVATE picopilot_cli picopilot_app_config picopilot_rt picopilot_system)
target_compile_definitions(picopilot PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
set_target_properties(picopilot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

include(GNUInstallDirs)
install(TARGETS picopilot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
