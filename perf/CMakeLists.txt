# Latency benchmarks: they report percentiles and ratios, they never fail a build or a test.
file(GLOB bench_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
list(SORT bench_lists)
foreach(bench_list ${bench_lists})
  get_filename_component(bench_dir ${bench_list} DIRECTORY)
  add_subdirectory(${bench_dir})
endforeach()
