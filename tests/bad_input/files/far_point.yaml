# Bad on purpose (tests/config app_cli.bad_far_point): its map has one point 1e6 m away.
map: far_point.json
mission: drive
start: {x: 2, y: 2, theta: 0}
