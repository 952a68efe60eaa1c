# config: what `cmake --install` puts on the robot computer besides the executable: the
# configuration (<etc>/picopilot), the maps and scenarios (<prefix>/share/picopilot), the systemd
# units and the service user (sysusers.d). <etc> is /etc for the prefix /usr, <prefix>/etc
# otherwise, and the units go to /lib/systemd/system for /usr, <prefix>/lib/systemd/system
# otherwise (install_layout.cmake). Both are decided at install time, so they follow --prefix.
include(GNUInstallDirs)
find_program(IOX_ROUDI iox-roudi PATHS /usr/bin REQUIRED)

# The configuration files, relative to this folder; robots/ is installed whole. The package marks
# every one as a conffile (PICOPILOT_CONFFILES, relative to <etc>/picopilot).
set(config_files picopilot.yaml roudi.toml ros.env picopilot.rviz)
file(GLOB robot_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS robots/*)
set(PICOPILOT_CONFFILES ${config_files} ${robot_files} PARENT_SCOPE)

install(CODE "set(PICOPILOT_CONFIG_SOURCES \"${CMAKE_CURRENT_SOURCE_DIR}\")
              set(PICOPILOT_CONFIG_FILES \"${config_files}\")")
install(SCRIPT install_config.cmake)
install(DIRECTORY ${PICOPILOT_SOURCE_DIR}/maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/picopilot/maps
        PATTERN tools EXCLUDE)
install(FILES ${PICOPILOT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES picopilot.sysusers DESTINATION lib/sysusers.d RENAME picopilot.conf)
install(CODE "set(PICOPILOT_UNIT_SOURCES \"${CMAKE_CURRENT_SOURCE_DIR}/systemd\")
              set(IOX_ROUDI \"${IOX_ROUDI}\")")
install(SCRIPT systemd/install_units.cmake)
