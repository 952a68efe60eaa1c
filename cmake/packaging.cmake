# packaging: `cpack -G DEB` in the build folder makes picopilot_<version>_<arch>.deb: what
# `cmake --install` installs with the prefix /usr (so /etc/picopilot and /lib/systemd/system,
# config/install_layout.cmake), the maintainer scripts, triggers and copyright of packaging/debian/,
# and the conffiles list, changelog and gzipped manual page (packaging/picopilot.1) made here.
# The version is PICOPILOT_VERSION (cmake/version.cmake). Dependencies: the runtime libraries
# dpkg-shlibdeps finds in the executable and the library, and the programs the units run.
# README "Deployment" tells how to install it.
include(GNUInstallDirs)
set(PICOPILOT_MAINTAINER "picopilot maintainers <maintainers@users.noreply.picopilot.example>"
    CACHE STRING "the package's Maintainer field and changelog signature (Name <address>)")
set(pkg_build ${CMAKE_BINARY_DIR}/packaging)
set(pkg_source ${PROJECT_SOURCE_DIR}/packaging/debian)

# conffiles: every configuration file, so an update keeps the user's edits (dpkg asks, or keeps
# the edited one with --force-confold).
set(conffiles "")
foreach(f ${PICOPILOT_CONFFILES})
  string(APPEND conffiles "/etc/picopilot/${f}\n")
endforeach()
file(WRITE ${pkg_build}/conffiles "${conffiles}")
file(COPY ${pkg_source}/postinst ${pkg_source}/prerm ${pkg_source}/postrm DESTINATION ${pkg_build}
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# The changelog of a native package (changelog.gz), dated by the commit built, and the manual page,
# both compressed as lintian expects (gzip -9n: no name, no time stamp).
set(CPACK_PACKAGE_CONTACT "${PICOPILOT_MAINTAINER}")
set(PICOPILOT_CHANGELOG_DATE "")
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" log -1 --format=%aD
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE PICOPILOT_CHANGELOG_DATE
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(NOT PICOPILOT_CHANGELOG_DATE)
  execute_process(COMMAND date -R OUTPUT_VARIABLE PICOPILOT_CHANGELOG_DATE OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
configure_file(${pkg_source}/changelog.in ${pkg_build}/changelog @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/packaging/picopilot.1 ${pkg_build}/picopilot.1 COPYONLY)
foreach(f changelog picopilot.1)
  execute_process(COMMAND gzip -9nf ${pkg_build}/${f} RESULT_VARIABLE gzip_rc)
  if(NOT gzip_rc EQUAL 0)
    message(FATAL_ERROR "packaging: gzip -9n ${pkg_build}/${f} failed (${gzip_rc})")
  endif()
endforeach()
install(FILES ${pkg_build}/picopilot.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${pkg_build}/changelog.gz ${pkg_source}/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME picopilot)
set(CPACK_PACKAGE_VERSION "${PICOPILOT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "real-time controller for the PICO robot")
# The synopsis is the summary above; this is the extended description under it.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "picopilot drives PICO, the holonomic robot of the TU/e Mobile Robot Control
course: it escapes a room and visits hospital cabinets in a given order on a
known map, around boxes, people and closing doors, with a safety monitor as
the only writer of the base command.
.
This package holds the picopilot executable with its simulator and referee,
the maps and scenarios, the configuration in /etc/picopilot, the systemd
units (none is enabled or started on install), the service user picopilot,
and libemc-framework with its headers for the course's emc::IO programs.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # picopilot_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Installed with the prefix /usr into a staging DESTDIR, whatever CMAKE_INSTALL_PREFIX the build has.
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
# iox-roudi (picopilot-roudi.service) and systemd-sysusers (postinst); deb-systemd-invoke comes
# with init-system-helpers, which is essential.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "iceoryx, systemd | systemd-standalone-sysusers | systemd-sysusers")
# roscore for picopilot-roscore.service, speech, and the rviz view of /etc/picopilot/picopilot.rviz.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ros-core, espeak-ng, rviz")
# triggers: ldconfig, for libemc-framework.so in /usr/lib.
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${pkg_build}/conffiles ${pkg_source}/triggers
    ${pkg_build}/postinst ${pkg_build}/prerm ${pkg_build}/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
