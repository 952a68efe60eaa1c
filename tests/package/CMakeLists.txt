# The Debian package end to end (issue 19): built from a fresh clone, lintian, then as root install,
# the hospital demo with the installed paths, an upgrade to a higher version, remove and purge.
# Labels "package" and "root": skip it with `ctest -LE package`; it skips itself (exit 77) when not
# root, without dpkg, cpack, lintian or git, or when picopilot is already installed on the machine.
# 4 to 8 minutes on this 2-core machine (a 3.3 to 7.5-minute build without the tests, depending on
# what else runs; an 8 to 11-second incremental rebuild; lintian 5 s; the lockstep demo 4 s), plus
# any wait for the RouDi lock: RUN_SERIAL keeps its compile away from the timing tests. PICOPILOT_ROUDI_LOCK (environment), when set, is a file
# the demo run holds an flock on (this machine's convention for one RouDi at a time).
add_test(NAME package_deb
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PICOPILOT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(package_deb PROPERTIES LABELS "package;root" RUN_SERIAL TRUE TIMEOUT 3600
                     SKIP_RETURN_CODE 77 RESOURCE_LOCK roudi)
