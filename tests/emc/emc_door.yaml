# For the emc course-program test: a 5 x 4 m room whose east wall has a 1 m doorway with a closed
# door in it, 1.5 m ahead of the robot's centre; the closet behind it ends 2.5 m ahead.
map: door_room.json
mission: drive
start: {x: 3.5, y: 2.0, theta: 0.0}
time_limit_s: 40
seed: 1
doors:
  - {index: 0, closed_at_start: true}
