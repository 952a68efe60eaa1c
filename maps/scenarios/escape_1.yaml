# Escape room 1: 4 x 5 m, a 1 m corridor leaving the east wall; random start in the room.
map: ../escape_room_1.json
mission: escape
start: random
finish_line: [[7.0, 2.0], [7.0, 3.0]]   # 3 m beyond the room's inner wall face at x = 4
time_limit_s: 300                        # the challenge's 5 minutes
seed: 1
