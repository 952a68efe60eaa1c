# A hand-drawn grid world (issue 17): maps/clinic_grid.pgm, made by maps/tools/make_grid_world.py.
# Curved walls (the west room's partition, the round room in the north-east), a pillar, chairs,
# plant pots and a table in the image; two boxes the map does not know. Five cabinets.
map: ../clinic_grid.yaml
map_side: ../clinic_grid.side.yaml
mission: hospital
cabinets: [2, 0, 1, 4, 3]
start: random            # uniform in the side file's start area, any heading (from the seed)
time_limit_s: 600
seed: 1
boxes:
  - {x: 3.4, y: 2.6, theta: 0.4, length: 0.4, width: 0.3}
  - {x: 5.6, y: 4.3, theta: 1.1, length: 0.3, width: 0.3}
