# For `picopilot drive` diagonally: vx = vy > 0 moves the robot towards the north-east corner
# (x = 10, y = 10); its front is 1.1 m from the east wall, its left side 1.0 m from the north wall.
map: ../open_room.json
mission: drive
start: {x: 8.8, y: 8.8, theta: 0.0}
time_limit_s: 30
seed: 1
