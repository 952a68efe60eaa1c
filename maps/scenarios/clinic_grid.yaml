# A hand-drawn grid world (issue 17): maps/clinic_grid.pgm, made by maps/tools/make_grid_world.py.
# Curved walls (the west room's partition, the round room in the north-east), a pillar, chairs,
# plant pots and a table in the image; a box and a person the map does not know. Five cabinets.
map: ../clinic_grid.yaml
map_side: ../clinic_grid.side.yaml
mission: hospital
cabinets: [2, 0, 1, 4, 3]
start: random            # uniform in the side file's start area, any heading (from the seed)
time_limit_s: 600
seed: 1
boxes:
  - {x: 3.4, y: 2.6, theta: 0.4, length: 0.4, width: 0.3}
people:
  - {radius: 0.2, velocity: 0.3, start_s: 5.0, waypoints: [[2.9, 4.2], [4.6, 4.2]]}
