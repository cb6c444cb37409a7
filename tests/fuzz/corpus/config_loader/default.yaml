# motiond — embedded default configuration.
# A simulated planar 2-link arm (the rigid version of the flexible-joint study's arm) on one
# simulated bus at 1 kHz, under independent-joint PID with gravity feedforward, running a
# demonstration program through three waypoints. Print it with `motiond --print-default-config`.

clock: real            # real: CLOCK_MONOTONIC deadlines; sim: simulated time, as fast as the CPU allows

rt:
  period_us: 1000      # cycle period T; 125 = 8 kHz
  shift_us: 200        # wake this long before each SYNC instant t_k
  priority: 80         # SCHED_FIFO priority; 0 = SCHED_OTHER
  cpu: -1              # pin the RT thread to a CPU; -1 = not pinned
  lock_memory: true    # mlockall
  enforce: false       # true: refuse to start when any RT set-up step is refused
  overrun_limit: 10    # this many overruns in a row stop the group
  stack_prefault_kib: 512

log:
  level: info
  status_interval_s: 2.0

axes:
  - name: shoulder
    torque_limit_nm: 200.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 10.0
    jerk_limit_rad_s3: 100.0
    position_min_rad: -3.2
    position_max_rad: 3.2
    following_error_limit_rad: 0.2
    encoder_counts_per_rev: 131072
    initial_position_rad: 0.0
    friction: {coulomb_nm: 2.0, static_nm: 2.5, stribeck_velocity_rad_s: 0.05, viscous_nm_s: 0.5}
  - name: elbow
    torque_limit_nm: 200.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 10.0
    jerk_limit_rad_s3: 100.0
    position_min_rad: -3.2
    position_max_rad: 3.2
    following_error_limit_rad: 0.2
    encoder_counts_per_rev: 131072
    initial_position_rad: 0.0
    friction: {coulomb_nm: 0.5, static_nm: 0.6, stribeck_velocity_rad_s: 0.05, viscous_nm_s: 0.1}

buses:
  - name: sim0
    backend: sim
    plant: rigid_2link
    substeps: 10       # RK4 steps per cycle (10 kHz integration at 1 kHz)
    axes: [shoulder, elbow]

groups:
  - name: arm
    axes: [shoulder, elbow]
    law: pid
    velocity_filter_hz: 150.0
    pid:
      anti_windup: back_calculation   # none, conditional, back_calculation
      gravity_feedforward: true
      # Pole placement on each joint's inertia at the home pose J (kg m²), a triple pole at
      # -wn with wn = 30 rad/s: kp = 3 J wn², kd = 3 J wn, ki = J wn³.
      # shoulder J = 2.96, elbow J = 0.083.
      gains:
        - {kp: 7987.5, ki: 79875.0, kd: 266.25}
        - {kp: 225.0, ki: 2250.0, kd: 7.5}

program:
  enabled: true
  group: arm
  auto_enable: true
  waypoints:
    - [0.0, 0.0]
    - [1.0, -1.2]
    - [-0.5, 0.8]
  move_time_s: 2.0     # at least; stretched when the v/a/j limits need longer
  dwell_s: 0.5
  repeat: true
