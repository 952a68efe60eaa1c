# hospital_full.yaml on the hospital converted to a map_server grid (issue 17):
#   picopilot map convert maps/hospital.json maps/hospital_grid.yaml   (0.025 m)
# The hospital challenge at full difficulty: all 7 cabinets, 3 unknown boxes, 2 moving objects
# shuttling across the hallway and room R2, and R2's south door (6), the short way from the
# hallway to cabinet 6, shutting in front of the robot the first time it comes within 1.2 m of it.
# The end-to-end test runs it with 20 seeds and shuffled orders.
map: ../hospital_grid.yaml
map_side: ../hospital_grid.side.yaml
mission: hospital
cabinets: [4, 0, 6, 2, 5, 1, 3]
start: random            # uniform in the start area, any heading (from the seed)
time_limit_s: 600
seed: 3
boxes:
  - {x: 2.8, y: 1.0, theta: 0.3, length: 0.4, width: 0.3}
  - {x: 3.6, y: -1.0, theta: 0.0, length: 0.4, width: 0.4}
  - {x: 1.2, y: 3.5, theta: 0.8, length: 0.3, width: 0.3}
actors:
  - {length: 0.4, width: 0.3, velocity: 0.3, trigger_radius: 1.5, repeat: true,
     init_pose: [5.0, 2.0, 1.57], final_pose: [5.0, 3.5, 1.57]}
  - {length: 0.3, width: 0.3, velocity: 0.4, trigger_radius: 1.5, repeat: true,
     init_pose: [3.0, 3.0, 1.57], final_pose: [3.6, 3.0, 1.57]}
doors:
  - {index: 6, close_within_m: 1.2}
