# A course team's program as the course framework had them build it: a plain CMakeLists.txt that
# links `emc-framework` by name, with no find_package: the library and its headers come from the
# standard paths where `cmake --install` put them (/usr/local/lib, /usr/local/include).
cmake_minimum_required(VERSION 3.5)
project(emc_course_program CXX)

set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra -pedantic)

add_executable(main main.cpp)
target_link_libraries(main emc-framework)
