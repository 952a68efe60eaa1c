# Side file of clinic_grid.yaml (maps/tools/make_grid_world.py): cabinets and start area.
# Corners [x, y] in metres; a cabinet's front is its side from corner 0 to corner 1.
cabinets:
  - {corners: [[4.4, 0.6], [4, 0.6], [4, 0.2], [4.4, 0.2]]}  # cabinet 0
  - {corners: [[0.6, 2.8], [0.6, 3.2], [0.2, 3.2], [0.2, 2.8]]}  # cabinet 1
  - {corners: [[7.4, 5], [7.4, 4.6], [7.8, 4.6], [7.8, 5]]}  # cabinet 2
  - {corners: [[3.6, 5.4], [4, 5.4], [4, 5.8], [3.6, 5.8]]}  # cabinet 3
  - {corners: [[7.4, 2], [7.4, 1.6], [7.8, 1.6], [7.8, 2]]}  # cabinet 4
start_area: [[5.9, 2.5], [6.9, 2.5], [6.9, 3.5], [5.9, 3.5]]
