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

# The installed RouDi configuration gives the shared memory to the service group (sysusers.d):
# the lines that config/roudi.toml shows commented out.
set(roudi_toml "$ENV{DESTDIR}${PICOPILOT_CONFIG_DIR}/roudi.toml")
file(READ "${roudi_toml}" roudi)
string(REPLACE "#   reader = \"picopilot\"\n#   writer = \"picopilot\"\n"
               "reader = \"picopilot\"\nwriter = \"picopilot\"\n" roudi "${roudi}")
file(WRITE "${roudi_toml}" "${roudi}")
