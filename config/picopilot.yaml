# picopilot configuration: every parameter, validated at start. An unknown key, a wrong type or a
# value out of range stops the program with a message naming this file, the line, the key and the
# allowed values (exit status 2).

robot:                    # motion limits; never above the robot's 0.5 m/s and 1.2 rad/s
  max_speed: 0.5          # m/s, magnitude of (vx, vy), [0, 0.5]
  max_turn_rate: 1.2      # rad/s, [0, 1.2]
  max_accel: 1.0          # m/s^2, [0.05, 10]
  max_angular_accel: 3.0  # rad/s^2, [0.05, 20]

# One entry per task: period_ms and deadline_ms (deadline <= period), SCHED_FIFO priority 1..99
# (higher runs first), cpu -1 (any) or 0..CPUs-1, optional stack_kb (default 256).
threads:
  demo_scan:    {period_ms: 33.333, deadline_ms: 10, priority: 80, cpu: -1}   # 30 Hz laser scans
  demo_fast:    {period_ms: 10, deadline_ms: 5, priority: 85, cpu: -1}        # 100 Hz odometry
  demo_consume: {period_ms: 100, deadline_ms: 20, priority: 70, cpu: -1}      # on every sample
  health:       {period_ms: 1000, deadline_ms: 100, priority: 10, cpu: -1}    # heartbeats, 1 Hz

bus:
  mode: embedded          # embedded: RouDi inside picopilot; external: iox-roudi -c config/roudi.toml

health:
  print_period_s: 1.0     # a health line this often while running; 0: only the table at exit
