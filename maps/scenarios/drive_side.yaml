# For `picopilot drive` sideways: vy > 0 moves the robot towards the north wall (inner face at
# y = 10), 1.5 m from its centre, 1.3 m from its left side.
map: ../open_room.json
mission: drive
start: {x: 5.0, y: 8.5, theta: 0.0}
time_limit_s: 30
seed: 1
