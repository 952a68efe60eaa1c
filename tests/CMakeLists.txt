# Catch2 (v2) tests, one folder per module. Tests that start an iceoryx RouDi take the ctest
# resource lock "roudi": iceoryx allows one RouDi per machine.
include(Catch)
add_library(picopilot_catch_main OBJECT catch_main.cpp)
target_link_libraries(picopilot_catch_main PUBLIC Catch2::Catch2)

# picopilot_add_test(NAME sources... LIBS libs... [ROUDI | END_TO_END])
# END_TO_END: whole runs on the in-process bus; they need no RouDi (no lock, so they run in
# parallel) but stay out of the "unit" label and the sanitizer builds, as when they needed one.
function(picopilot_add_test name)
  cmake_parse_arguments(arg "ROUDI;END_TO_END" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE picopilot_catch_main ${arg_LIBS})
  target_compile_definitions(${name} PRIVATE PICOPILOT_SOURCE_DIR="${PICOPILOT_SOURCE_DIR}")
  if(arg_ROUDI)
    catch_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES RESOURCE_LOCK roudi)
  elseif(arg_END_TO_END)
    catch_discover_tests(${name} TEST_PREFIX "${name}." PROPERTIES LABELS end_to_end)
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
