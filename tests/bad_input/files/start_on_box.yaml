# Bad on purpose (tests/config app_cli.bad_start_on_box): a box stands where the robot starts.
map: hospital.json
mission: drive
start: {x: 3.25, y: -2.5, theta: 1.57}
boxes: [{x: 3.25, y: -2.5}]
