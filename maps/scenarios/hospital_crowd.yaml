# The hospital with a crowded hallway (issue 13): hospital_full's 7 cabinets, boxes, its trolley in
# R2 and its door shutting, L2's door shutting too, and 3 people who walk the hallway in both
# directions and do not avoid the robot (as in the course's simulator), one of them also into room
# L3 (cabinet 4) and out again through the doorway the robot uses; faults during the run: a laser
# dropout, wheel slip and an odometry jump. The robot has to get out of the people's way. The
# end-to-end test runs it with 20 seeds and shuffled orders.
map: ../hospital.json
mission: hospital
cabinets: [4, 0, 6, 2, 5, 1, 3]
start: random            # uniform in the start area, any heading (from the seed)
time_limit_s: 600
seed: 3
boxes:
  - {x: 2.8, y: 1.0, theta: 0.3, length: 0.4, width: 0.3}
  - {x: 3.6, y: -1.0, theta: 0.0, length: 0.4, width: 0.4}
  - {x: 1.2, y: 3.5, theta: 0.8, length: 0.3, width: 0.3}
actors:
  - {length: 0.4, width: 0.3, velocity: 0.3, trigger_radius: 1.5, repeat: true,
     init_pose: [5.0, 2.0, 1.57], final_pose: [5.0, 3.5, 1.57]}
people:
  # The people walk the hallway's northern 4.5 m, where the doors to L3, L4 and R2 are; they turn
  # short of the box at y = 1 (nobody walks through a box).
  # Down the hallway's west half first, then back up: 0.4 m/s.
  - {radius: 0.2, velocity: 0.4, start_s: 0.0, waypoints: [[2.95, 6.0], [2.95, 1.7]]}
  # Up and down the east half, faster, from 20 s: 0.5 m/s.
  - {radius: 0.2, velocity: 0.5, start_s: 20.0, waypoints: [[3.55, 6.1], [3.55, 1.7]]}
  # Up the middle, into L3 through its doorway and out again, on to the north end and back: 0.3 m/s.
  - {radius: 0.2, velocity: 0.3, start_s: 10.0,
     waypoints: [[3.3, 1.9], [3.3, 3.25], [1.5, 3.25], [3.3, 3.25], [3.3, 5.6]]}
doors:
  - {index: 6, close_within_m: 1.2}   # R2's south door shuts in front of the robot
  - {index: 1, close_within_m: 1.0}   # so does L2's: cabinets 2 and 3 are reached through L1
faults:
  - {kind: laser_dropout, from_s: 25.0, to_s: 26.0}
  - {kind: wheel_slip, from_s: 45.0, to_s: 60.0, magnitude: 0.2}
  - {kind: odom_jump, from_s: 80.0, magnitude: 0.3}
  - {kind: laser_dropout, from_s: 110.0, to_s: 110.5}
