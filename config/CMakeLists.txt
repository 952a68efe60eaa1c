# config: what `cmake --install` puts on the robot computer besides the executable: the
# configuration (<etc>/picopilot), the maps and scenarios (<prefix>/share/picopilot) and the systemd
# units (<prefix>/lib/systemd/system, on systemd's search path for /usr and /usr/local). <etc> is
# /etc for the prefix /usr, <prefix>/etc otherwise (GNUInstallDirs' rule). The units are written at
# install time, so they name the prefix actually installed to (also with --prefix).
include(GNUInstallDirs)
find_program(IOX_ROUDI iox-roudi PATHS /usr/bin REQUIRED)

install(FILES picopilot.yaml roudi.toml ros.env picopilot.rviz DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/picopilot)
install(DIRECTORY robots DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/picopilot)
install(DIRECTORY ${PICOPILOT_SOURCE_DIR}/maps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/picopilot/maps
        PATTERN tools EXCLUDE)
install(FILES ${PICOPILOT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(CODE "set(PICOPILOT_UNIT_SOURCES \"${CMAKE_CURRENT_SOURCE_DIR}/systemd\")
              set(IOX_ROUDI \"${IOX_ROUDI}\")")
install(SCRIPT systemd/install_units.cmake)
