# For `picopilot drive`: a 0.4 m box 0.5 m ahead of the robot's front (x 2.6..3.0). Turned round
# (`--cmd '0,0,1.2/2.7;-0.5,0,0/8'`), the robot backs towards the box it can no longer see: the safety
# monitor remembers it and the floor it saw free on the way, and stops 5 cm short.
map: ../open_room.json
mission: drive
start: {x: 2.0, y: 5.0, theta: 0.0}
boxes:
  - {x: 2.8, y: 5.0}
time_limit_s: 30
seed: 1
