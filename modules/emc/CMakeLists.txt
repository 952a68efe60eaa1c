# emc: the course's emc framework API (emc::IO, emc::Rate; <emc/io.h>, <emc/data.h>, <emc/odom.h>,
# <emc/rate.h>) on picopilot's bus, so the course teams' programs build unchanged and drive the
# simulated PICO of `picopilot sim` through the safety monitor.
#   picopilot_emc   the message mapping and the Ctrl-C flag, plain C++ (tested on their own)
#   emc-framework   libemc-framework.so, what a course program links (`target_link_libraries(main
#                   emc-framework)`); `cmake --install` puts it in ${CMAKE_INSTALL_LIBDIR} and the
#                   headers in ${CMAKE_INSTALL_INCLUDEDIR}/emc.
include(GNUInstallDirs)

add_library(picopilot_emc STATIC convert.cpp stop_signal.cpp)
target_link_libraries(picopilot_emc PUBLIC picopilot_msgs)

add_library(emc-framework SHARED communication.cpp io.cpp rate.cpp)
target_link_libraries(emc-framework PRIVATE picopilot_emc picopilot_rt)
# In the build tree <emc/io.h> resolves through modules/ (picopilot_core's include root).
target_include_directories(emc-framework INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Self-contained apart from system and Debian libraries (iceoryx, libstdc++): our static libraries
# go into the .so, so they (and picopilot_rt, set here rather than globally) are built as PIC.
# Only the emc:: API is exported; --exclude-libs keeps the static libraries' symbols (pp::, and
# the iceoryx templates they instantiate) out of the program's namespace.
set_target_properties(picopilot_emc picopilot_rt PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(emc-framework PROPERTIES
  OUTPUT_NAME emc-framework
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(emc-framework PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)

install(TARGETS emc-framework LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES api.h data.h io.h odom.h rate.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/emc)
