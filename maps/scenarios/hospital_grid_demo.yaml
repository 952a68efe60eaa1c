# hospital_demo.yaml on the hospital converted to a map_server grid (issue 17):
#   picopilot map convert maps/hospital.json maps/hospital_grid.yaml   (0.025 m)
# Hospital demo: three cabinets; the L2 door (1) is closed from the start, so cabinet 3 is reached
# through L1 and the L1-L2 door (2); the south door of R2 (6) closes at 60 s, so cabinet 6 is
# reached through its north door (8). A box stands in the hallway, a trolley (actor) rolls across R2
# when the robot comes near, and a person walks the hallway's north end.
map: ../hospital_grid.yaml
map_side: ../hospital_grid.side.yaml
mission: hospital
cabinets: [1, 3, 6]
start: random            # uniform in the map's start area, any heading (from the seed)
time_limit_s: 600
seed: 1
boxes:
  - {x: 2.8, y: 1.0, theta: 0.3, length: 0.4, width: 0.3}
actors:
  - {length: 0.4, width: 0.3, velocity: 0.3, trigger_radius: 1.5, repeat: false,
     init_pose: [5.0, 2.0, 1.57], final_pose: [5.0, 3.5, 1.57]}
people:
  - {radius: 0.2, velocity: 0.4, start_s: 10.0, waypoints: [[3.6, 4.6], [3.6, 6.1]]}
doors:
  - {index: 1, closed_at_start: true}
  - {index: 6, closed_from_s: 60.0}
