# The Debian package end to end (issue 19): built from a fresh clone, lintian, then as root install,
# the hospital demo with the installed paths, an upgrade to a higher version, remove and purge.
# Labels "package" and "root": skip it with `ctest -LE package`; it skips itself (exit 77) when not
# root, without dpkg, cpack, lintian or git, or when picopilot is already installed on the machine.
# About 10 to 15 minutes (one build of the executable, one incremental rebuild): RUN_SERIAL keeps
# its compile away from the timing tests. PICOPILOT_ROUDI_LOCK (environment), when set, is a file
# the demo run holds an flock on (this machine's convention for one RouDi at a time).
add_test(NAME package_deb
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PICOPILOT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(package_deb PROPERTIES LABELS "package;root" RUN_SERIAL TRUE TIMEOUT 3600
                     SKIP_RETURN_CODE 77 RESOURCE_LOCK roudi)
