# picopilot: real-time controller for the PICO robot (TU/e Mobile Robot Control).
# Layout: rt/ is the runtime, modules/<name>/ one library per module, tests/ and perf/ beside them.
cmake_minimum_required(VERSION 3.16)
project(picopilot VERSION 0.1.0 LANGUAGES CXX)
include(cmake/version.cmake)  # PICOPILOT_VERSION (with the suffix) and PICOPILOT_GIT_COMMIT

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# A sanitizer build (scripts/check_sanitizers.sh): "address,undefined" or "thread". Line tables
# only and -O1, so the build stays fast and the reports still name the line.
set(PICOPILOT_SANITIZE "" CACHE STRING "sanitizers to build with (address,undefined or thread); empty: none")
if(PICOPILOT_SANITIZE)
  add_compile_options(-fsanitize=${PICOPILOT_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all -O1 -g1)
  add_link_options(-fsanitize=${PICOPILOT_SANITIZE})
endif()

# Every dependency is a Debian package installed by scripts/setup.sh; nothing is downloaded here.
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(iceoryx_posh 2.0 REQUIRED)
find_package(iceoryx_hoofs 2.0 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Catch2 2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

set(PICOPILOT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(rt)
add_subdirectory(config)  # installed files: configuration, maps, systemd units
# Each module folder holds its own CMakeLists.txt; target names are resolved at generate time,
# so the (sorted) order of the folders does not matter.
file(GLOB module_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS modules/*/CMakeLists.txt)
list(SORT module_lists)
foreach(module_list ${module_lists})
  get_filename_component(module_dir ${module_list} DIRECTORY)
  add_subdirectory(${module_dir})
endforeach()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(perf)
include(cmake/packaging.cmake)  # cpack -G DEB: picopilot_VERSION_ARCH.deb
