# For `picopilot drive` turning next to a wall: the robot's centre 0.25 m from the east wall
# (x = 10), its front 0.15 m from it. The footprint's half-diagonal is 0.224 m, so a full turn
# would bring a corner to 2.6 cm of the wall: the safety monitor must stop the turn at 5 cm.
map: ../open_room.json
mission: drive
start: {x: 9.75, y: 5.0, theta: 0.0}
time_limit_s: 30
seed: 1
