# ros_link: PICO over ROS 1 (Debian's roscpp and message packages; scripts/setup.sh installs them).
#   picopilot_ros_convert  the robot profile, message checks and conversions, the stamp mapper:
#                          plain C++ on the ROS message types, tested without a ROS master
#   picopilot_ros_link     the base bridge (RosBase), the watch topics for rviz (RosWatch) and the
#                          stand-in robot (RosSim): roscpp on threads of their own
pkg_check_modules(ROS REQUIRED IMPORTED_TARGET roscpp sensor_msgs nav_msgs geometry_msgs std_msgs tf2_msgs)

add_library(picopilot_ros_convert STATIC robot_profile.cpp ros_convert.cpp stamp_mapper.cpp)
target_link_libraries(picopilot_ros_convert PUBLIC picopilot_config picopilot_msgs picopilot_core PkgConfig::ROS)

add_library(picopilot_ros_link STATIC ros_base.cpp ros_session.cpp ros_sim.cpp ros_watch.cpp)
target_link_libraries(picopilot_ros_link PUBLIC picopilot_ros_convert picopilot_rt picopilot_nodes
                      picopilot_emc picopilot_map PkgConfig::ROS)
