# picopilot configuration: every parameter, validated at start. An unknown key, a wrong type or a
# value out of range stops the program with a message naming this file, the line, the key and the
# allowed values (exit status 2).

# Motion limits the safety monitor enforces; never above the robot's 0.5 m/s and 1.2 rad/s.
# The defaults sit 0.6 % below them: each wheel may turn up to 0.2 % faster than commanded, and
# the limits hold for the true motion, not only for the command.
robot:
  max_speed: 0.497        # m/s, magnitude of (vx, vy), [0, 0.5]
  max_turn_rate: 1.193    # rad/s, [0, 1.2]
  max_accel: 1.0          # m/s^2, [0.05, 10]
  max_angular_accel: 3.0  # rad/s^2, [0.05, 20]

# One entry per task: period_ms and deadline_ms (deadline <= period), SCHED_FIFO priority 1..99
# (higher runs first), cpu -1 (any) or 0..CPUs-1, optional stack_kb (default 256).
threads:
  demo_scan:    {period_ms: 33.333, deadline_ms: 10, priority: 80, cpu: -1}   # 30 Hz laser scans
  demo_fast:    {period_ms: 10, deadline_ms: 5, priority: 85, cpu: -1}        # 100 Hz odometry
  demo_consume: {period_ms: 100, deadline_ms: 20, priority: 70, cpu: -1}      # on every sample
  # The controller. The safety monitor has the highest priority; data flows down the list.
  safety:       {period_ms: 10, deadline_ms: 5, priority: 90, cpu: -1}        # 100 Hz + every scan/request
  sim_base:     {period_ms: 10, deadline_ms: 10, priority: 85, cpu: -1}       # simulated base, 100 Hz
  sim_sensors:  {period_ms: 33.333, deadline_ms: 20, priority: 84, cpu: -1}   # simulated laser + odometry, 30 Hz
  sensing:      {period_ms: 33.333, deadline_ms: 10, priority: 80, cpu: -1}   # + every raw scan/odometry
  localization: {period_ms: 33.333, deadline_ms: 30, priority: 70, cpu: -1}   # + every validated sample
  obstacles:    {period_ms: 33.333, deadline_ms: 30, priority: 65, cpu: -1}   # + every validated scan
  control:      {period_ms: 20, deadline_ms: 10, priority: 60, cpu: -1}       # local planner, 50 Hz
  planning:     {period_ms: 200, deadline_ms: 100, priority: 50, cpu: -1}     # global planner, 5 Hz
  mission:      {period_ms: 100, deadline_ms: 50, priority: 40, cpu: -1}      # hospital decisions, 10 Hz
  escape:       {period_ms: 20, deadline_ms: 10, priority: 60, cpu: -1}       # escape room, 50 Hz
  teleop:       {period_ms: 20, deadline_ms: 10, priority: 60, cpu: -1}       # picopilot drive, 50 Hz
  # Heartbeats: fast enough for safety.heartbeat_max_age.
  health:       {period_ms: 50, deadline_ms: 20, priority: 20, cpu: -1}

bus:
  mode: embedded          # embedded: RouDi inside picopilot; external: iox-roudi -c config/roudi.toml

health:
  print_period_s: 1.0     # a health line this often while running; 0: only the table at exit

safety:                   # the independent safety monitor (modules/safety)
  max_brake: 2.0          # m/s^2 the stop assumes and uses, [0.1, 10]
  max_angular_brake: 6.0  # rad/s^2, [0.1, 30]
  dynamic_speed: 0.3      # m/s at most while a dynamic object is within dynamic_radius, [0, 0.3]
  dynamic_radius: 0.8     # m, [0.8, 5]
  obstacles_max_age: 0.25 # s; older Obstacles: assume a dynamic object is near, [0.01, 10]
  min_clearance: 0.06     # m between footprint and any laser point: 5 cm plus 1 cm of laser noise, [0.05, 0.5]
  scan_max_age: 0.0667    # s: 2 laser periods, [0.01, 1]
  odom_max_age: 0.1       # s, [0.01, 1]
  command_max_age: 0.08   # s without a request (4 control periods): stop, [0.01, 1]
  heartbeat_max_age: 0.25 # s without progress of a watched thread: stop, [0.01, 10]
  max_deadline_misses: 3  # within deadline_window, of a watched thread: stop, [0, 63]
  deadline_window: 1.0    # s, [0.01, 100]
  recovery_hold: 0.5      # s a fault must stay clear before moving again, [0, 100]
  min_valid_fraction: 0.8 # of the beams must be finite (NaN/inf: broken), [0.001, 1]
  min_returns: 10         # beams returning a point; fewer: the laser is blind, [0, 1000]

sim:                      # the built-in simulator (modules/sim)
  max_linear_accel: 2.0   # m/s^2 of the base; 0: instant, as the course simulator, [0, 100]
  max_angular_accel: 6.0  # rad/s^2, [0, 100]
  dead_man_s: 0.2         # s without a command: the base stops, [0.01, 10]
  keep_last_command: false  # true: apply the last command forever (the course simulator)
  range_noise_sigma: 0.005  # m, laser noise, [0, 0.1]
  no_return: zero         # what a beam that hits nothing reads: zero | infinity | beyond_max
  wheel_factor_max: 0.002 # odometry drift: wheel speeds off by 1 + U(-max, max), [0, 0.1]
  wheel_factor_period_s: 6.0  # s between re-draws of the wheel factors, [0.1, 1000]
  odom_noise_xy: 0.0      # m/sqrt(m) extra odometry noise, [0, 0.1]
  odom_noise_theta: 0.0   # rad/sqrt(rad), [0, 0.1]

localization:             # particle filter and scan-to-map refinement (modules/localization)
  min_particles: 300      # [50, 100000]
  max_particles: 5000     # KLD-adaptive up to this, [50, 100000]
  filter_beams: 80        # beams per particle at most, [10, 1000]
  refine_beams: 1000      # beams for the refinement, [10, 1024]
  agreement_distance: 0.05  # m: a beam agrees with the map this close to it, [0.005, 0.5]
  agreement_converged: 0.6  # fraction of agreeing beams needed for "converged", [0.05, 1]

escape:                   # escape room (modules/mission)
  strategy: gap           # gap: find the exit as a gap in the wall; wall-follow: the seed's wall follower
  max_speed: 0.4          # m/s, [0.05, 0.5]
  stop_travel: 3.5        # m into the corridor where the robot stops (rule: more than 3 m), [3.1, 10]
