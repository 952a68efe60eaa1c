# Catch2 (v2) tests, one folder per module. Tests that start an iceoryx RouDi take the ctest
# resource lock "roudi": iceoryx allows one RouDi per machine.
include(Catch)
add_library(picopilot_catch_main OBJECT catch_main.cpp)
target_link_libraries(picopilot_catch_main PUBLIC Catch2::Catch2)

# picopilot_add_test(NAME sources... LIBS libs... [ROUDI])
function(picopilot_add_test name)
  cmake_parse_arguments(arg "ROUDI" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE picopilot_catch_main ${arg_LIBS})
  target_compile_definitions(${name} PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
  if(arg_ROUDI)
    catch_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES RESOURCE_LOCK roudi)
  else()
    # Needs no RouDi: labelled "unit" and built by the unit_tests target (the sanitizer builds).
    catch_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS unit)
    set_property(GLOBAL APPEND PROPERTY picopilot_unit_tests ${name})
  endif()
endfunction()

file(GLOB test_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
list(SORT test_lists)
foreach(test_list ${test_lists})
  get_filename_component(test_dir ${test_list} DIRECTORY)
  add_subdirectory(${test_dir})
endforeach()

get_property(unit_tests GLOBAL PROPERTY picopilot_unit_tests)
add_custom_target(unit_tests DEPENDS ${unit_tests})
