# Runs at install time (install(SCRIPT) in config/CMakeLists.txt): writes the systemd units for the
# prefix being installed to (../install_layout.cmake), honouring DESTDIR.
include("${PICOPILOT_UNIT_SOURCES}/../install_layout.cmake")
set(CMAKE_INSTALL_FULL_BINDIR "${prefix}/bin")
set(PICOPILOT_DOC_DIR "${prefix}/share/doc/picopilot")
set(PICOPILOT_SCENARIO "${prefix}/share/picopilot/maps/scenarios/hospital_demo.yaml")
set(unit_dir "$ENV{DESTDIR}${PICOPILOT_UNIT_DIR}")

# The sandbox and the bus namespace every unit shares, written into each (one place to change them).
file(READ "${PICOPILOT_UNIT_SOURCES}/sandbox.conf" PICOPILOT_SANDBOX)
file(READ "${PICOPILOT_UNIT_SOURCES}/bus.conf" PICOPILOT_BUS)
string(STRIP "${PICOPILOT_SANDBOX}" PICOPILOT_SANDBOX)
string(STRIP "${PICOPILOT_BUS}" PICOPILOT_BUS)

file(GLOB units "${PICOPILOT_UNIT_SOURCES}/*.service.in")
foreach(unit_in ${units})
  get_filename_component(name "${unit_in}" NAME)
  string(REGEX REPLACE "\\.in$" "" name "${name}")
  message(STATUS "Installing: ${unit_dir}/${name}")
  configure_file("${unit_in}" "${unit_dir}/${name}" @ONLY)
endforeach()
