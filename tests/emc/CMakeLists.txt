# emc compatibility library tests: the message mapping, the Ctrl-C flag, Rate; the public headers
# as C++11; and the course program end to end (install, plain CMake build, picopilot sim, report).
picopilot_add_test(emc_unit_test
  SOURCES convert_test.cpp stop_signal_test.cpp rate_test.cpp
  LIBS picopilot_emc emc-framework)

add_library(emc_cxx11_headers OBJECT cxx11_headers.cpp)
target_include_directories(emc_cxx11_headers PRIVATE ${PICOPILOT_SOURCE_DIR}/modules)
set_target_properties(emc_cxx11_headers PROPERTIES CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(emc_cxx11_headers PRIVATE -Wall -Wextra -pedantic -Werror)

# Starts picopilot sim (an embedded RouDi): holds the roudi lock. About 15 s when the machine is free.
add_test(NAME emc_course_program
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_course_program.sh ${CMAKE_BINARY_DIR}
                 ${PICOPILOT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/course_run $<TARGET_FILE:picopilot>)
set_tests_properties(emc_course_program PROPERTIES RESOURCE_LOCK roudi TIMEOUT 300)
