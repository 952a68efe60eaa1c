# Kidnapping: on the way to its first cabinet the robot is carried 2 m away (odometry does not
# notice). Localization must see that it is lost and recover; the mission then carries on.
map: ../hospital.json
mission: hospital
cabinets: [4, 0]
start: random
time_limit_s: 600
seed: 1
faults:
  - {kind: kidnap, from_s: 12.0, magnitude: 2.0}
