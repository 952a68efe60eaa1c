# version: the one place picopilot's version comes from. PICOPILOT_VERSION is the project version
# (project() in the top CMakeLists.txt) followed by the cache variable PICOPILOT_VERSION_SUFFIX;
# PICOPILOT_GIT_COMMIT is `git describe --always --dirty` of the source tree when CMake configures
# ("unknown" outside a git checkout). Both reach the executable (rt/version.cpp.in) and the
# Debian package (cmake/packaging.cmake). A new commit or checkout reconfigures.
set(PICOPILOT_VERSION_SUFFIX "" CACHE STRING
    "appended to the project version, e.g. +rebuild1 (Debian order: + sorts higher, ~ lower)")
if(NOT PICOPILOT_VERSION_SUFFIX MATCHES "^[A-Za-z0-9.+~]*$")
  message(FATAL_ERROR "PICOPILOT_VERSION_SUFFIX '${PICOPILOT_VERSION_SUFFIX}': only letters, digits "
                      "and . + ~ may follow the version (it becomes part of the Debian version)")
endif()
set(PICOPILOT_VERSION "${PROJECT_VERSION}${PICOPILOT_VERSION_SUFFIX}")

set(PICOPILOT_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" RESULT_VARIABLE git_rc
                  OUTPUT_VARIABLE git_out OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_rc EQUAL 0 AND git_out)
    set(PICOPILOT_GIT_COMMIT "${git_out}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --absolute-git-dir
                    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                    OUTPUT_VARIABLE git_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(EXISTS "${git_dir}/logs/HEAD")  # moves on every commit, checkout and reset
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${git_dir}/logs/HEAD")
    endif()
  endif()
endif()
message(STATUS "picopilot ${PICOPILOT_VERSION} (git ${PICOPILOT_GIT_COMMIT})")
