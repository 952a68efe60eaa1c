# ros_link: the message checks, the stamp mapper and the robot profile on their own (no master);
# then picopilot over ROS against its stand-in robot (ros-sim) with a roscore of the test's own on
# a free loopback port, bad ROS input from a small publisher, and a robot that goes away.
picopilot_add_test(ros_link_test
  SOURCES ros_convert_test.cpp stamp_mapper_test.cpp robot_profile_test.cpp
  LIBS picopilot_ros_convert)

picopilot_add_test(ros_system_test
  SOURCES ros_system_test.cpp ros_input_test.cpp
          ${PICOPILOT_SOURCE_DIR}/tests/support/child_process.cpp
          ${PICOPILOT_SOURCE_DIR}/tests/support/ros_master.cpp
          ${PICOPILOT_SOURCE_DIR}/tests/support/fake_systemd.cpp
  LIBS picopilot_ros_link picopilot_safety nlohmann_json::nlohmann_json
  ROUDI)
target_compile_definitions(ros_system_test PRIVATE PICOPILOT_EXE="$<TARGET_FILE:picopilot>")
add_dependencies(ros_system_test picopilot)
