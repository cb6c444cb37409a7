# Every key the loader knows, each with a value other than its default (the test checks both).
# backend, plant and law have a single choice today, so they are the exception.
clock: sim
rt:
  period_us: 125
  shift_us: 40
  priority: 70
  cpu: 1
  lock_memory: false
  enforce: true
  overrun_limit: 3
  stack_prefault_kib: 256
log:
  level: debug
  status_interval_s: 0.5
axes:
  - name: hip
    torque_limit_nm: 50.5
    velocity_limit_rad_s: 2.5
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -2.5
    position_max_rad: 2.75
    following_error_limit_rad: 0.1
    encoder_counts_per_rev: 4096
    initial_position_rad: 0.25
    friction:
      coulomb_nm: 1.5
      static_nm: 1.75
      stribeck_velocity_rad_s: 0.02
      viscous_nm_s: 0.3
  - name: knee
    torque_limit_nm: 20
    velocity_limit_rad_s: 4.5
    acceleration_limit_rad_s2: 12.5
    jerk_limit_rad_s3: 150
    position_min_rad: -1.5
    position_max_rad: 1.25
    following_error_limit_rad: 0.05
    encoder_counts_per_rev: 1e6
    initial_position_rad: -0.5
    friction: {coulomb_nm: 0.25, static_nm: 0.5, stribeck_velocity_rad_s: 0.2, viscous_nm_s: 0.05}
buses:
  - name: leg_bus
    backend: sim
    plant: rigid_2link
    substeps: 4
    axes: [hip, knee]
groups:
  - name: leg
    axes: [hip, knee]
    law: pid
    velocity_filter_hz: 200
    pid:
      anti_windup: conditional
      gravity_feedforward: false
      gains:
        - {kp: 100.0, ki: 50.0, kd: 5.0, kaw: 2.0}
        - {kp: 30.0, ki: 10.0, kd: 1.5, kaw: 4.0}
program:
  enabled: false
  group: leg
  auto_enable: false
  waypoints:
    - [0.5, -0.25]
    - [-1.0, 1.0]
  move_time_s: 1.5
  dwell_s: 0.25
  repeat: false
