# PICO as the course's framework (2018-2020) shows it over ROS 1: picopilot's robot profile for
# `--base ros`. Another robot (the course's later ones use /transformed_scan, /odom, /cmd_vel,
# /open_door, /text_to_speech/input and base_link) gets a copy of this file with its own names.
# Every key is required; the ranges are checked at start-up.
name: pico
topics:
  laser: /pico/laser          # sensor_msgs/LaserScan, robot -> controller (30 Hz, 1000 beams)
  odom: /pico/odom            # nav_msgs/Odometry, robot -> controller (30 Hz)
  cmd_vel: /pico/cmd_vel      # geometry_msgs/Twist: the safety monitor's base reference, held by the robot
  open_door: /pico/open_door  # std_msgs/Empty: the door bell
  speak: /pico/speak          # std_msgs/String: text to speech
frames:
  map: map                    # the known map (rviz's fixed frame)
  odom: odomframe             # the robot's odometry frame
  base: base_link             # the robot's centre
  laser: /pico/laser          # the laser, mounted at the centre
# Must be PICO's (core/robot.hpp): the planners and the safety monitor are built around it.
footprint: {x_min: -0.10, x_max: 0.10, y_min: -0.20, y_max: 0.20}
limits:
  max_speed: 0.5              # m/s the robot accepts, [0, 0.5]; the safety monitor stays at or below it
  max_turn_rate: 1.2          # rad/s, [0, 1.2]
laser:
  min_beams: 100              # fewer and a scan is refused, [1, 1024] (the bus holds 1024)
  max_nan_fraction: 0.01      # more NaN beams and a scan is refused, [0, 1]; +-inf reads as no return
link:
  sensor_timeout: 0.25        # s without laser or odometry: the robot is lost, [0.05, 2]
  master_check_period: 0.5    # s between looks at the ROS master, [0.1, 10]
  stamp_max_lag: 0.5          # s a stamp may be older than the fastest delivery, [0.01, 5]
  stamp_max_lead: 0.5         # s a stamp may be newer, [0.01, 5]
  stamp_reanchor: 2.0         # s of shifted stamps on every message: the robot's clock jumped, [0.1, 60]
  command_timeout: 0.1        # s without a safety command: a zero reference is sent, [0.02, 1]
watch:                        # for rviz and rosbag on a laptop
  prefix: /picopilot          # /picopilot/pose, /path, /map, /safety (and /tf)
  rate_hz: 10                 # [0.5, 50]
