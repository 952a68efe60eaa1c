# rt: the runtime (clocks, tasks, executors, histograms, logging, health) and the iceoryx bus.
# The only place with threads, iceoryx and systemd; modules stay plain C++.
# version.cpp is written at configure time (cmake/version.cmake); only it changes with the version.
configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(picopilot_rt
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  bus.cpp
  inproc_bus.cpp
  clock.cpp
  cpu_dma_latency.cpp
  health.cpp
  histogram.cpp
  lockstep_executor.cpp
  log.cpp
  owner_gate.cpp
  realtime_executor.cpp
  service_notify.cpp
  task.cpp
  waitset.cpp
)
target_include_directories(picopilot_rt PUBLIC ${PICOPILOT_SOURCE_DIR})
target_link_libraries(picopilot_rt
  PUBLIC picopilot_msgs iceoryx_posh::iceoryx_posh iceoryx_hoofs::iceoryx_hoofs Threads::Threads
  PRIVATE iceoryx_posh::iceoryx_posh_roudi PkgConfig::SYSTEMD)
