# picopilot configuration: every parameter, validated at start. An unknown key, a wrong type or a
# value out of range stops the program with a message naming this file, the line, the key and the
# allowed values (exit status 2). "Every parameter" is every one a robotics engineer tunes: speeds,
# clearances, timeouts, budgets, tolerances, gains, resolutions. The module sections ship the
# program's compiled defaults (tests/config/shipped_config_test.cpp). What stays in the code:
# the robot's fixed geometry and laser layout (modules/core/robot.hpp), what the program sets per
# run (which threads the safety monitor watches), and numerical internals (particle filter and
# scan-matching constants, path smoothing weights, line extraction, sweep steps, buffer sizes).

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
  demo_scan:    {period_ms: 33.333333, deadline_ms: 10, priority: 80, cpu: -1}   # 30 Hz laser scans
  demo_fast:    {period_ms: 10, deadline_ms: 5, priority: 85, cpu: -1}        # 100 Hz odometry
  demo_consume: {period_ms: 100, deadline_ms: 20, priority: 70, cpu: -1}      # on every sample
  # The controller. The safety monitor has the highest priority; data flows down the list.
  safety:       {period_ms: 10, deadline_ms: 5, priority: 90, cpu: -1}        # 100 Hz + every scan/request
  sim_base:     {period_ms: 10, deadline_ms: 10, priority: 85, cpu: -1}       # simulated base, 100 Hz
  sim_sensors:  {period_ms: 33.333333, deadline_ms: 20, priority: 84, cpu: -1}   # simulated laser + odometry, 30 Hz
  sensing:      {period_ms: 33.333333, deadline_ms: 10, priority: 80, cpu: -1}   # + every raw scan/odometry
  localization: {period_ms: 33.333333, deadline_ms: 30, priority: 70, cpu: -1}   # + every validated sample
  obstacles:    {period_ms: 33.333333, deadline_ms: 30, priority: 65, cpu: -1}   # + every validated scan
  control:      {period_ms: 40, deadline_ms: 10, priority: 60, cpu: -1}       # every obstacle list (once a scan); period: fallback
  planning:     {period_ms: 200, deadline_ms: 100, priority: 50, cpu: -1}     # global planner, 5 Hz
  mission:      {period_ms: 100, deadline_ms: 50, priority: 40, cpu: -1}      # hospital decisions, 10 Hz
  escape:       {period_ms: 40, deadline_ms: 10, priority: 60, cpu: -1}       # every scan; period: fallback
  teleop:       {period_ms: 20, deadline_ms: 10, priority: 60, cpu: -1}       # picopilot drive, 50 Hz
  ros_link:     {period_ms: 20, deadline_ms: 10, priority: 30, cpu: -1}       # is the robot over ROS still there? (base ros)
  # Heartbeats: fast enough for safety.heartbeat_max_age.
  health:       {period_ms: 50, deadline_ms: 20, priority: 20, cpu: -1}

# What picopilot drives (--base and --robot override): sim, the built-in simulator with the
# scenario's world; or ros, the robot over ROS 1 (ROS_MASTER_URI), its topics, frames, limits and
# link timeouts in the robot profile named here (relative to this file's folder).
base:
  kind: sim
  robot: robots/pico.yaml

bus:
  mode: embedded          # embedded: RouDi inside picopilot; external: iox-roudi -c config/roudi.toml

health:
  print_period_s: 1.0     # s between health lines while running; 0: only the table at exit, [0, 3600]

safety:                   # the independent safety monitor (modules/safety)
  max_brake: 2.0          # m/s^2 the stop assumes and uses, [0.1, 10]
  max_angular_brake: 6.0  # rad/s^2, [0.1, 30]
  dynamic_speed: 0.3      # m/s at most while a dynamic object is within dynamic_radius, [0, 0.3]
  dynamic_radius: 0.8     # m, [0.8, 5]
  obstacles_max_age: 0.25 # s; older Obstacles: assume a dynamic object is near, [0.01, 10]
  min_clearance: 0.06     # m between footprint and any laser point: 5 cm plus 1 cm of laser noise, [0.05, 0.5]
  scan_max_age: 0.0667    # s: 2 laser periods, [0.01, 1]
  odom_max_age: 0.1       # s, [0.01, 1]
  command_max_age: 0.08   # s without a request (2 control fallback periods, 2.4 scans): stop, [0.01, 1]
  heartbeat_max_age: 0.25 # s without progress of a watched thread: stop, [0.01, 10]
  max_deadline_misses: 3  # within deadline_window, of a watched thread: stop, [0, 63]
  deadline_window: 1.0    # s, [0.01, 100]
  recovery_hold: 0.5      # s a fault must stay clear before moving again, [0, 100]
  min_valid_fraction: 0.8 # of the beams must be finite (NaN/inf: broken), [0.001, 1]
  min_returns: 10         # beams returning a point; fewer: the laser is blind, [0, 1000]
  fault_brake: 2.0        # m/s^2 of the stop ramp after a fault; not below max_brake, [0.1, 10]
  fault_angular_brake: 6.0  # rad/s^2; not below max_angular_brake, [0.1, 30]
  max_unseen_speed: 0.2   # m/s backwards at most: the laser sees only +-2 rad, [0, 0.5]
  self_hit_depth: 0.02    # m: beams ending deeper inside the footprint are the robot, not obstacles, [0, 0.1]
  compensate_motion: true # move the scan to the present with odometry (false: its age counts as reaction time)
  actuation_delay: 0.0    # s of base latency added to the reaction time, [0, 0.5]
  rotate_when_blocked: true  # a blocked request: try its rotation alone, then its translation alone
  max_sight_age: 0.5      # s: laser points older than this allow no motion; not below scan_max_age, [0.05, 5]
  frozen_scan_limit: 2    # identical successors of a scan beyond this: frozen laser, [1, 1000]
  odom_jump_speed: 1.0    # m/s: faster apparent motion between two odometry samples is a jump, [0.5, 10]
  odom_jump_distance: 0.02  # m allowed on top of odom_jump_speed * dt, [0, 1]
  odom_jump_turn_rate: 3.0  # rad/s, [1.2, 30]
  odom_jump_angle: 0.1    # rad allowed on top of odom_jump_turn_rate * dt, [0, 1]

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
  actor_pause_margin_m: 0.3     # m beyond their half-diagonal: people pause while the robot is this close; negative: never, [-1, 2]
  start_clearance_m: 0.1        # m a random start keeps the footprint from everything, [0, 1]
  person_in_front_gap_m: 0.3    # m ahead of the footprint where the person_in_front fault appears (unless the fault gives one), [0, 5]
  person_in_front_radius_m: 0.2 # m, [0.05, 1]
  box_in_path_gap_m: 0.6        # m ahead of the footprint where the box_in_path fault appears, [0, 5]
  box_in_path_size_m: 0.4       # m, side of the box, [0.05, 2]

localization:             # particle filter and scan-to-map refinement (modules/localization)
  min_particles: 300      # [50, 100000]
  max_particles: 5000     # KLD-adaptive up to this, [50, 100000]
  filter_beams: 80        # beams per particle at most, [10, 1000]
  refine_beams: 1000      # beams for the refinement, [10, 1024]
  agreement_distance: 0.05  # m: a beam agrees with the map this close to it, [0.005, 0.5]
  agreement_converged: 0.6  # fraction of agreeing beams needed for "converged", [0.05, 1]
  field_resolution: 0.02  # m per cell of the likelihood field, [0.005, 0.2]
  free_clearance: 0.10    # m from static walls for particles sampled in free space, [0, 0.5]
  min_filter_beams: 30    # beams per particle at least; not above filter_beams, [1, 1000]
  max_beam_evaluations: 150000  # particles x beams per update at most (the time budget); at least min_filter_beams x min_particles, [1000, 100000000]
  sigma_hit_min: 0.05     # m: sensor model std once converged, [0.005, 1]
  sigma_hit_max: 0.20     # m: ... while the cloud is wide; not below sigma_hit_min, [0.005, 2]
  alpha_xx: 0.10          # m of x (y) error per m of x (y) motion, [0, 1]
  alpha_xy: 0.05          # m of x (y) error per m of y (x) motion, [0, 1]
  alpha_xt: 0.02          # m of x, y error per rad of rotation, [0, 1]
  alpha_tt: 0.10          # rad per rad, [0, 1]
  alpha_tx: 0.05          # rad per m, [0, 1]
  jitter_xy: 0.01         # m added per update while not converged, [0, 0.2]
  jitter_theta: 0.01      # rad, [0, 0.2]
  update_min_translation: 0.02  # m of motion before the filter runs again once converged, [0, 1]
  update_min_rotation: 0.0349   # rad (2 deg), [0, 1]
  refine_max_correction: 0.5    # m: a refinement moving further is rejected, [0.01, 5]
  agreement_lost: 0.4     # fraction below which a converged track is a bad scan; below agreement_converged, [0, 1]
  converged_spread_xy: 0.10     # m of particle spread at most for "converged", [0.005, 2]
  converged_spread_theta: 0.0873  # rad (5 deg), [0.005, 1]
  consistency_xy: 0.20    # m between refined pose and filter mode at most, [0.01, 2]
  consistency_theta: 0.10 # rad, [0.01, 1]
  converge_count: 5       # consecutive good scans to declare converged, [1, 1000]
  suspect_count: 3        # consecutive bad scans that drop "converged", [1, 1000]
  lost_count: 10          # consecutive bad scans to give the track up (global search); not below suspect_count, [1, 10000]
  min_valid_beams: 30     # fewer valid beams: the scan is not used, [3, 1000]
  stuck_count: 30         # scans a tight cloud may fail the convergence gate before a global restart, [1, 10000]
  stuck_search_radius: 0.30  # m: at start-up, before that restart, refine from rings of poses this far round the cloud (0: none), [0, 2]
  far_range: 1.0          # m: a beam longer than this sees past the robot's surroundings, [0.1, 10]
  far_fraction_converged: 0.10  # of the valid beams must be that long to converge (boxed in: no), [0, 1]
  # Global check (kidnapping): the whole map is swept a slice per scan; a distinct pose that
  # explains the scan better than the track for global_check_confirm scans in a row takes over.
  global_check: true
  global_check_agreement: 0.85  # fraction of agreeing beams a challenger needs at least, [0.5, 1]
  global_check_margin: 0.15     # by which it must beat the track's agreement, [0, 0.99]
  global_check_confirm: 10      # consecutive scans, [1, 1000]
  mask_margin: 0.10             # m beyond a tracked person's half-diagonal: beams ending there are the person, not the map, [0, 1]

escape:                   # escape room (modules/mission)
  strategy: gap           # gap: find the exit as a gap in the wall; wall-follow: the seed's wall follower
  max_speed: 0.4          # m/s, [0.05, 0.5]
  stop_travel: 3.5        # m into the corridor where the robot stops (rule: more than 3 m), [3.1, 10]
  max_turn: 1.0           # rad/s, [0.05, 1.2]
  search_turn_rate: 0.8   # rad/s while looking around for the exit, [0.05, 1.2]
  search_overlap: 0.3     # rad looked beyond one full turn before moving, [0, 3.14159]
  search_timeout_s: 15.0  # s of searching, then relocate, [1, 300]
  relocate_speed: 0.30    # m/s, [0.01, 0.5]
  relocate_timeout_s: 15.0  # s, [1, 300]
  approach_speed: 0.35    # m/s towards the corridor entrance, [0.01, 0.5]
  pre_entrance: 0.50      # m before the entrance line, on the centre line: the approach point, [0, 3]
  approach_tolerance: 0.08          # m, [0.005, 0.5]
  approach_heading_tolerance: 0.08  # rad, [0.005, 0.5]
  approach_timeout_s: 40.0  # s, [1, 600]
  confirm_detections: 2   # consistent sightings before an opening is a candidate, [1, 100]
  exit_depth: 1.0         # m seen behind an opening's entrance line: no alcove but the exit, [0.3, 5]
  idle_limit_s: 10.0      # s standing still: a small safe move (rule: 25 s; a refused request should not cost more), [1, 24]
  gap:                    # the exit as a gap in the wall
    min_width: 0.40               # m (rules: 0.5-1.5 m, with margin), [0.1, 3]
    max_width: 1.80               # m; not below min_width, [0.1, 5]
    collinear_angle: 0.10         # rad between the two wall pieces, [0, 1]
    collinear_offset: 0.10        # m of each piece's ends from the other's line, [0, 1]
    min_depth: 0.40               # m behind the line for a beam to count as free, [0.05, 5]
    min_free_beams: 3             # [1, 1000]
    min_free_fraction: 0.2        # of the opening's beams, [0, 1]
    occlusion_tolerance: 0.08     # m: a point this far in front of the line blocks the gap, [0, 1]
    min_piece_length: 0.25        # m: each side of the gap must be a real piece of wall, [0, 3]
    corner_piece_length: 0.60     # m: in the corner case the room wall's piece, longer than a box's face, [0, 5]
    perpendicular_tolerance: 0.15 # rad: the corner case's side wall is this square, [0, 1]
    on_line_tolerance: 0.05       # m: a point this close to the line inside the opening ..., [0, 0.5]
    edge_margin: 0.10             # m: ... and this far from both edges is wall, not opening, [0, 1]
    side_margin: 0.15             # m the crossing may lie beyond the side wall's seen end, [0, 1]
  corridor:               # driving down the corridor (its end: stop_travel above)
    speed: 0.30                   # m/s, [0.01, 0.5]
    lateral_gain: 1.5             # 1/s on the offset from the centre line, [0, 10]
    max_lateral: 0.20             # m/s, [0, 0.5]
    heading_gain: 1.5             # 1/s, [0, 10]
    max_turn: 1.0                 # rad/s, [0.05, 1.2]
    sideways_below_width: 0.60    # m: narrower corridors are passed sideways, [0, 3]
    min_travel: 3.3               # m: something ahead this far in ends the drive early; not above stop_travel, [3, 10]
    correction_gain: 0.3          # share of each scan's wall evidence applied to the centre line, [0, 1]
    front_stop: 0.30              # m: something this close ahead stops forward motion, [0.05, 2]
  free_direction:         # round boxes in the room: the direction nearest the target that is clear
    radius: 0.30                  # m: the disc round the footprint that must stay clear, [0.224, 1]
    lookahead: 0.8                # m checked ahead at most, [0.1, 5]
  clearance:              # the escape's own guard, inside the safety monitor's
    slow_distance: 0.15           # m from the footprint: slow down; not below stop_distance, [0, 1]
    stop_distance: 0.07           # m, [0.05, 0.5]
    push_speed: 0.05              # m/s away from a point closer than stop_distance, [0, 0.2]
  wall_follow:            # the seed's wall follower (strategy wall-follow; finding no exit, it falls back to the gap)
    speed: 0.35                   # m/s, [0.01, 0.5]
    wall_distance: 0.45           # m kept to the wall on the right, [0.25, 2]
    detect_distance: 0.60         # m: a wall this close in the forward cone, [0.25, 3]
    front_half_cone: 0.35         # rad, [0.01, 1.5]
    side_half_cone: 0.15          # rad around -pi/2: the exit look, [0.01, 1.5]
    exit_free_extra: 0.80         # m beyond wall_distance: "no wall on the right", [0, 5]
    exit_cone_beams: 36           # beams of the narrow forward cone of the exit phase, [1, 1000]
    exit_free_range: 1.5          # m the narrow cone must see past, [0.1, 10]
    corridor_max_width: 1.7       # m: a wall this close on the left too means "in the corridor", [0.3, 5]
    turn_rate: 0.6                # rad/s, [0.05, 1.2]
    max_turn_s: 8.0               # s bound on every rotate phase, [0.5, 60]
    find_wall_timeout_s: 30.0     # s, [1, 600]
    max_pass_distance: 2.0        # m: an opening wider than this is not the exit, [0.1, 10]
    follow_timeout_s: 150.0       # s, then give up (the caller falls back), [1, 600]

sensing:                  # checks of the laser and odometry before anyone uses them (modules/sensing)
  scan:                   # the laser (its layout is the robot's, modules/core/robot.hpp)
    min_valid_fraction: 0.02      # of the beams in range for a usable scan; out of the escape corridor's open end most return nothing, [0.001, 1]
    frozen_repeats: 1             # identical ranges in this many scans with new stamps: frozen; 0: no check, [0, 100]
    angle_tolerance: 0.0001       # rad the scan's angle_min and last angle may differ from the laser's, [0, 0.01]
    increment_tolerance: 0.000001 # rad on the angle increment, [0, 0.0001]
    range_limit_tolerance: 0.001  # m on range_min and range_max, [0, 0.1]
  odometry:               # jump detection on the wheel odometry
    max_speed: 0.5        # m/s the base can reach; faster apparent motion (times margin) is a jump, [0.05, 5]
    max_turn: 1.2         # rad/s, [0.05, 10]
    margin: 2.0           # factor on both before a delta counts as a jump, [1, 10]
    position_slack: 0.005 # m added to the allowed motion (timestamp jitter), [0, 0.1]
    angle_slack: 0.005    # rad, [0, 0.1]

obstacles:                # what the laser sees that the map does not explain (modules/obstacles)
  map_tolerance: 0.10     # m: a point this close to a wall, cabinet side or door is the map, [0.01, 0.5]
  grid_resolution: 0.025  # m per cell of the distance field to the map, [0.005, 0.2]
  grid_padding: 1.0       # m around the map; points beyond are ignored, [0, 10]
  cluster_gap: 0.15       # m between consecutive points of one cluster, [0.01, 1]
  min_cluster_points: 3   # fewer points: no object, [1, 1000]
  gate: 0.5               # m from a track's predicted centre (plus half its size) to associate, [0.05, 5]
  measurement_noise: 0.03 # m, std of a cluster centre, [0.001, 1]
  accel_noise: 1.0        # m/s^2, std of the constant-velocity model, [0.01, 20]
  initial_speed_std: 1.0  # m/s, velocity uncertainty of a new track, [0.01, 10]
  size_shrink_rate: 0.02  # m/s a track's remembered size fades when half of it is in view, [0, 1]
  dynamic_speed: 0.2      # m/s: faster than this for dynamic_after_s: dynamic, [0.01, 2]
  dynamic_after_s: 0.5    # s, [0, 10]
  static_speed: 0.1       # m/s: slower than this for static_after_s: static; below dynamic_speed, [0, 2]
  static_after_s: 1.0     # s, [0, 10]
  drop_after_s: 1.0       # s unseen: the track is dropped, [0.05, 10]
  blind_keep_s: 3.0       # s unseen a dynamic track out of the laser's view (behind) is kept, predicted, [0, 30]
  track_claim: 0.10       # m beyond a dynamic track's half-diagonal: points there are that track's, not a door's, [0, 1]
  publish_after_hits: 2   # measurements before a track is published, [1, 100]
  doors:                  # door states from the laser; a point within map_tolerance of a door is on it
    min_hits: 5           # points on the door in one scan: closed, [1, 1000]
    min_passes: 5         # beams through the doorway in one scan (and too few hits): open, [1, 1000]
    end_margin: 0.05      # m the doorway is shortened by at both jambs, [0, 0.5]

planning:                 # costmap and global planner (modules/planning)
  resolution: 0.05        # m per costmap cell, [0.01, 0.2]
  replan_period_s: 3.0    # s between replans of an unblocked path, [0.2, 60]
  costmap:                # inflation, obstacle marking and clearing, doors
    lethal_radius: 0.15           # m: robot centre this close to an obstacle cannot be there (0.10 half-width + 5 cm), [0.1, 1]
    circumscribed_radius: 0.274   # m: high but finite cost within (half-diagonal + 5 cm); not below lethal_radius, [0.1, 1.5]
    preferred_radius: 0.45        # m: the cost falls to 0 here (half-diagonal + 20 cm); not below circumscribed_radius, [0.1, 3]
    obstacle_decay_s: 30.0        # s a laser mark out of view is remembered, [0.1, 3600]
    tracked_decay_s: 2.0          # s a mark from the obstacle tracker is remembered, [0.05, 60]
    mark_dynamic: false           # true: dynamic objects enter the costmap too (the local planner avoids them anyway)
    dynamic_margin: 0.15          # m beyond a dynamic object's half-diagonal: laser endpoints there are that object (not marked, no door evidence), [0, 1]
    mark_range: 4.0               # m: laser endpoints farther than this are not marked, [0.1, 10]
    clear_range: 6.0              # m ray-trace clearing reaches at most, [0.1, 10]
    clear_on_no_return: true      # a beam with no return clears up to clear_range
    static_explained_radius: 0.10 # m: an endpoint this close to the map is the map, [0, 0.5]
    infer_doors: true             # door states from the laser open and close doors in the costmap
    door_min_beams: 4             # beams ending in a door (twice those passing) to close it, [1, 1000]
  planner:                # the path search on the costmap
    cost_weight: 3.0              # weight of the cell cost against distance, [0, 100]
    goal_region_radius: 0.6       # m around the goal searched for approach points, [0, 3]
    start_escape_radius: 0.4      # m of lethal cells crossable when starting in one, [0, 2]
    path_spacing: 0.10            # m between the smoothed path's points, [0.02, 1]

control:                  # local planner and recovery ladder (modules/control)
  mission_command_max_age_s: 0.3  # s: a mission turn request older than this is over, [0.02, 5]
  people_margin: 0.3              # m beyond a moving person's half-diagonal: returns there are not remembered for the blind side, [0, 1]
  limits:                 # what control asks for, local planner and recovery alike; the safety monitor clips to "robot"
    max_speed: 0.5        # m/s, [0.05, 0.5]
    max_turn: 1.2         # rad/s, [0.05, 1.2]
    accel: 1.0            # m/s^2, [0.05, 10]
    turn_accel: 3.0       # rad/s^2, [0.05, 30]
  local:                  # the local planner: sampled velocities, swept for collision, scored
    horizon_s: 1.2              # s of constant-velocity sweep checked for collision, [0.1, 5]
    score_horizon_s: 1.0        # s: where a trajectory's end pose is scored, [0.1, 5]
    stop_clearance: 0.08        # m the body is never planned closer to a laser point (5 cm + noise + margin), [0.05, 0.5]
    check_resolution: 0.01      # m sweep step, [0.001, 0.05]
    preferred_clearance: 0.20   # m kept from obstacles when there is room, [0, 1]
    dynamic_slow_radius: 0.95   # m footprint to a dynamic object: speed capped to dynamic_speed_cap, [0.8, 5]
    dynamic_speed_cap: 0.3      # m/s, [0, 0.3]
    dynamic_keep: 0.25          # m preferred between the body and a moving object's predicted box (a 1.5 m hallway leaves about 0.3), [0, 5]
    dynamic_horizon_s: 4.0      # s people are predicted ahead at their tracked velocity, [0.1, 10]
    dynamic_react_s: 0.5        # s a sample's change of velocity is carried on when judging where it leads, [0, 5]
    lookahead: 0.6              # m along the path for the pursuit point and heading, [0.1, 3]
    path_width: 0.3             # m that normalises the distance-to-path cost, [0.05, 2]
    heading_blend: 1.0          # m before the goal where the wanted heading becomes the goal's, [0, 5]
    blind_angle: 1.75           # rad: translating beyond this (unseen) only back along the trail, [0.5, pi]
    blind_speed: 0.1            # m/s at most there, [0, 0.5]
    trail_spacing: 0.05         # m between remembered trail points, [0.01, 0.5]
    trail_lookback: 0.2         # m: backing heads to where the robot was this far back, [0, 2]
    trail_cone: 0.8             # rad around that direction, [0.05, pi]
    final_approach_radius: 0.45 # m to the goal (path nearly done): the pose controller drives, [0.05, 3]
    final_approach_max: 1.0     # m: ... or path done and goal this close; not below final_approach_radius, [0.05, 5]
    final_speed: 0.25           # m/s of the pose controller, [0.01, 0.5]
    final_gain: 1.2             # 1/s on the position error, [0.1, 10]
    final_turn: 0.8             # rad/s, [0.05, 1.2]
    final_turn_gain: 1.5        # 1/s on the heading error, [0.1, 10]
    tolerance_xy: 0.03          # m: arrived, when the goal gives no tolerance, [0.005, 0.5]
    tolerance_theta: 0.035      # rad (2 degrees), [0.005, 0.5]
    arrive_speed: 0.02          # m/s: ... and nearly stopped, [0, 0.2]
    arrive_turn: 0.05           # rad/s, [0, 0.5]
    weights:                    # trajectory cost weights (no unit)
      progress: 1.0             # towards the lookahead point, [0, 100]
      path: 0.5                 # distance from the path, [0, 100]
      heading: 0.3              # heading error, [0, 100]
      clearance: 0.3            # closeness to obstacles within preferred_clearance, [0, 100]
      dynamic: 4.0              # predicted closeness to dynamic objects within dynamic_keep, [0, 100]
      speed: 0.1                # slowness, [0, 100]
      collision: 2.0            # time to collision within the horizon, [0, 100]
  recovery:               # stuck detection and the ladder: clear, rotate, back off, alternative route, wait
    progress_step: 0.10         # m of goal distance (0.2 m per rad of heading) that counts as progress, [0.01, 2]
    no_progress_s: 8.0          # s without progress: stuck, [0.5, 120]
    blocked_s: 3.0              # s of the local planner blocked: stuck, [0.1, 60]
    dynamic_patience_s: 5.0     # s added to both while a dynamic object is near, [0, 120]
    dynamic_near: 1.2           # m footprint to object: "near", [0, 5]
    oscillation_flips: 6        # command reversals within oscillation_window_s without progress: stuck, [1, 100]
    oscillation_window_s: 6.0   # s, [0.5, 120]
    clear_budget_s: 2.0         # s for the ladder's first step, clearing the costmap, [0, 60]
    rotate_budget_s: 7.0        # s for rotating in place (about a full turn), [0, 60]
    back_off_budget_s: 4.0      # s for backing off, [0, 60]
    alternative_budget_s: 15.0  # s for an alternative route, [0, 300]
    wait_budget_s: 10.0         # s of waiting, [0, 300]
    total_budget_s: 90.0        # s of recovery per goal; then the goal has failed, [1, 3600]
    rotate_speed: 0.9           # rad/s, [0.05, 1.2]
    back_off_speed: 0.1         # m/s (the safety monitor allows 0.2 backwards), [0.01, 0.2]
    back_off_distance: 0.2      # m, [0, 1]
    stop_clearance: 0.06        # m recovery motions keep from every point, [0.05, 0.5]
    blind_angle: 1.75           # rad: directions beyond are unseen, never backed into, [0.5, pi]
    block_ahead: 0.6            # m ahead: where the block point goes when no obstacle is seen, [0.1, 3]
    idle_limit_s: 20.0          # s standing still: a nudge (rule: 25 s), [1, 24]
    nudge_distance: 0.05        # m, [0.005, 0.5]
    nudge_speed: 0.1            # m/s, [0.01, 0.5]
    still_speed: 0.01           # m/s: below this and still_turn the robot stands still, [0, 0.1]
    still_turn: 0.05            # rad/s, [0, 0.5]

hospital:                 # hospital challenge decisions (modules/mission)
  converge_hold_s: 1.0        # s converged continuously before the first goal, [0, 30]
  localize_turn_rate: 0.8     # rad/s turning while not converged (the start area in view within 4 s), [0, 1.2]
  localize_sweep_s: 15.0      # s, then the turn reverses, [1, 300]
  localize_report_s: 30.0     # s between "still localizing" events, [1, 3600]
  lost_debounce_s: 0.5        # s not converged mid-run: lost, [0, 10]
  goal_tolerance_xy: 0.08     # m at a cabinet (at most a quarter of its front), [0.005, 0.5]
  goal_tolerance_theta: 0.05  # rad, [0.005, 0.5]
  facing_tolerance: 0.12      # rad: facing the cabinet by the pose estimate (rule: 10 degrees), [0.01, 0.1745]
  settle_s: 2.0               # s after arriving to be in the square and facing, [0, 60]
  turn_after_repositions: 2   # in the square but off the heading after this many: turn in place, [0, 100]
  turn_gain: 1.0              # 1/s on the heading error while turning to face, [0.1, 10]
  turn_rate: 0.3              # rad/s at most, [0.01, 1.2]
  turn_timeout_s: 6.0         # s, then reposition again, [0.5, 120]
  front_confirm_steps: 3      # consecutive laser checks that the cabinet is in front, [1, 100]
  front_window_s: 1.5         # s for the front check before a nudge, [0.1, 60]
  max_nudges: 3               # nudge pattern +a, -2a, +a, [0, 100]
  nudge_turn_rate: 0.15       # rad/s, [0.01, 1.2]
  nudge_s: 0.4                # s of one unit of nudge (a = rate * nudge_s), [0.01, 10]
  nudge_pause_s: 0.6          # s still after each nudge, [0, 10]
  announce_hold_s: 1.0        # s standing at the cabinet after the announcement, [0, 30]
  route_retry_s: 3.0          # s after "no route" before asking again, [0.1, 60]
  blocked_replan_s: 10.0      # s blocked: re-issue the goal (replan), [0.5, 300]
  nav_timeout_s: 180.0        # s without arriving: re-issue the goal, [1, 3600]
  idle_limit_s: 20.0          # s standing still: a small safe move (rule: 25 s), [1, 24]
  idle_move_s: 1.5            # s of that move, [0.1, 10]
  idle_turn_rate: 0.3         # rad/s, [0.01, 1.2]
  still_distance: 0.05        # m: moving less than this ... , [0.001, 1]
  still_angle: 0.10           # rad: ... and turning less than this counts as still, [0.001, 1]
