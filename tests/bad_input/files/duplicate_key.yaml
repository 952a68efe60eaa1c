# Bad on purpose (tests/config app_cli.bad_duplicate_key): the seed is given twice.
map: hospital.json
mission: drive
start: {x: 3.25, y: -2.5, theta: 1.57}
seed: 1
seed: 2
