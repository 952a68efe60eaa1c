# For `picopilot drive` backwards into a wall the laser never saw: the robot faces east with the west
# wall (x = 0) 0.9 m behind its centre, 0.8 m behind its rear edge, out of the laser's +-2 rad view.
# The safety monitor may back up only into space it has seen: here only its start disc.
map: ../open_room.json
mission: drive
start: {x: 0.9, y: 5.0, theta: 0.0}
time_limit_s: 30
seed: 1
