# For `picopilot drive`: the robot in open space, 8 m of free floor ahead (the 10 x 10 m room's
# east wall is at x = 10), 3 m or more to either side.
map: ../open_room.json
mission: drive
start: {x: 2.0, y: 5.0, theta: 0.0}
time_limit_s: 30
seed: 1
