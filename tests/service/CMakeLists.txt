# The robot-computer setup: the installed files and systemd units (systemd-analyze verify), and the
# two-process setup (iox-roudi, picopilot safety, picopilot controller) with a controller killed
# mid-drive, and a stranger on the bus publishing commands, scans and requests. All hold the roudi lock: the first connects to whatever RouDi runs, the second starts one.
picopilot_add_test(service_test
  SOURCES two_process_test.cpp intrusion_test.cpp ${PICOPILOT_SOURCE_DIR}/tests/support/child_process.cpp
          ${PICOPILOT_SOURCE_DIR}/tests/support/fake_systemd.cpp
  LIBS picopilot_rt picopilot_safety nlohmann_json::nlohmann_json
  ROUDI)
target_compile_definitions(service_test PRIVATE PICOPILOT_EXE="$<TARGET_FILE:picopilot>")
add_dependencies(service_test picopilot)

add_test(NAME service_install_units
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_units_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/installed)
set_tests_properties(service_install_units PROPERTIES RESOURCE_LOCK roudi TIMEOUT 120 SKIP_RETURN_CODE 77)

# Who may use the bus (throwaway users, as root) and real-time scheduling without privilege.
add_test(NAME service_bus_access
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bus_access_test.sh $<TARGET_FILE:picopilot> ${PICOPILOT_SOURCE_DIR})
set_tests_properties(service_bus_access PROPERTIES RESOURCE_LOCK roudi TIMEOUT 180 SKIP_RETURN_CODE 77)
