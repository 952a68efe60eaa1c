# Escape room 2: 3.5 x 3.2 m, a narrow 0.6 m corridor leaving the south wall near its west corner;
# the robot starts in the far corner with its back to the exit.
map: ../escape_room_2.json
mission: escape
start: {x: 2.9, y: 2.6, theta: 0.6}
finish_line: [[0.3, -3.0], [0.9, -3.0]]  # 3 m beyond the room's inner wall face at y = 0
time_limit_s: 300
seed: 2
