# Runs at install time (install(SCRIPT) in config/CMakeLists.txt): installs the configuration into
# <etc>/picopilot for the prefix being installed to (install_layout.cmake), honouring DESTDIR.
# A plain install(FILES DESTINATION etc/...) would put it in /usr/etc for --prefix /usr.
include("${PICOPILOT_CONFIG_SOURCES}/install_layout.cmake")
set(files)
foreach(f ${PICOPILOT_CONFIG_FILES})
  list(APPEND files "${PICOPILOT_CONFIG_SOURCES}/${f}")
endforeach()
file(INSTALL DESTINATION "${PICOPILOT_CONFIG_DIR}" TYPE FILE FILES ${files})
file(INSTALL DESTINATION "${PICOPILOT_CONFIG_DIR}" TYPE DIRECTORY FILES "${PICOPILOT_CONFIG_SOURCES}/robots")
