# Bad on purpose (tests/config app_cli.bad_time_limit): a time limit that would run for ever.
map: hospital.json
mission: drive
start: {x: 3.25, y: -2.5, theta: 1.57}
time_limit_s: 1e300
