# Side file of hospital_grid.yaml (picopilot map convert from maps/hospital.json): what the image cannot say.
# Corners [x, y] in metres, map frame; a cabinet's front is its side from corner 0 to corner 1.
cabinets:
  - {corners: [[6.1, -2.8], [6.1, -3.2], [6.5, -3.2], [6.5, -2.8]]}  # cabinet 0, front pose (5.9, -3, 0)
  - {corners: [[1.9, -2.4], [1.9, -2.8], [2.3, -2.8], [2.3, -2.4]]}  # cabinet 1, front pose (1.7, -2.6, 0)
  - {corners: [[0.6, -0.8], [0.6, -0.4], [0.2, -0.4], [0.2, -0.8]]}  # cabinet 2, front pose (0.8, -0.6, 3.142)
  - {corners: [[0.6, 0.2], [0.6, 0.6], [0.2, 0.6], [0.2, 0.2]]}  # cabinet 3, front pose (0.8, 0.4, 3.142)
  - {corners: [[1.9, 2.6], [1.9, 2.2], [2.3, 2.2], [2.3, 2.6]]}  # cabinet 4, front pose (1.7, 2.4, 0)
  - {corners: [[0.6, 5.8], [0.6, 6.2], [0.2, 6.2], [0.2, 5.8]]}  # cabinet 5, front pose (0.8, 6, 3.142)
  - {corners: [[6.1, 3], [6.1, 2.6], [6.5, 2.6], [6.5, 3]]}  # cabinet 6, front pose (5.9, 2.8, 0)
doors:
  - {corners: [[2.3, -2.2], [2.5, -2.2], [2.5, -1.3], [2.3, -1.3]]}  # door 0
  - {corners: [[2.3, -0.3], [2.5, -0.3], [2.5, 0.6], [2.3, 0.6]]}  # door 1
  - {corners: [[0.9, -1.3], [1.8, -1.3], [1.8, -1.1], [0.9, -1.1]]}  # door 2
  - {corners: [[2.3, 2.8], [2.5, 2.8], [2.5, 3.7], [2.3, 3.7]]}  # door 3
  - {corners: [[2.3, 4.4], [2.5, 4.4], [2.5, 5.3], [2.3, 5.3]]}  # door 4
  - {corners: [[4, -2], [4.2, -2], [4.2, -1.1], [4, -1.1]]}  # door 5
  - {corners: [[4, 1], [4.2, 1], [4.2, 1.9], [4, 1.9]]}  # door 6
  - {corners: [[5, -0.6], [5.9, -0.6], [5.9, -0.4], [5, -0.4]]}  # door 7
  - {corners: [[4, 3.4], [4.2, 3.4], [4.2, 4.3], [4, 4.3]]}  # door 8
  - {corners: [[4, 5.2], [4.2, 5.2], [4.2, 6.1], [4, 6.1]]}  # door 9
start_area: [[2.75, -3], [3.75, -3], [3.75, -2], [2.75, -2]]
