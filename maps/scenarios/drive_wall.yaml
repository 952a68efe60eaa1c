# For `picopilot drive`: the robot facing a wall 1.5 m ahead of its centre (1.4 m ahead of its
# front): the east wall's inner face is at x = 10.
map: ../open_room.json
mission: drive
start: {x: 8.5, y: 5.0, theta: 0.0}
time_limit_s: 30
seed: 1
