# install_layout: the folders an install uses outside <prefix>, decided when `cmake --install` (or
# cpack) runs, so that --prefix chooses them. Included by install_config.cmake and
# systemd/install_units.cmake; modules/app/data_paths.cpp finds the configuration by the same rule.
#   prefix /usr:        /etc/picopilot, units in /lib/systemd/system (where Debian 12 packages put them)
#   any other prefix P: P/etc/picopilot, units in P/lib/systemd/system
set(prefix "${CMAKE_INSTALL_PREFIX}")
if(prefix STREQUAL "/usr")
  set(PICOPILOT_CONFIG_DIR "/etc/picopilot")
  set(PICOPILOT_UNIT_DIR "/lib/systemd/system")
else()
  set(PICOPILOT_CONFIG_DIR "${prefix}/etc/picopilot")
  set(PICOPILOT_UNIT_DIR "${prefix}/lib/systemd/system")
endif()
