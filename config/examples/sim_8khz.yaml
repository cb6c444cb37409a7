# The default arm at 8 kHz on simulated time: the loop runs as fast as the CPU allows, so a
# long program finishes quickly and deterministically (tests, studies, CI).
clock: sim

rt:
  period_us: 125       # 8 kHz
  shift_us: 40
  overrun_limit: 10

log:
  level: info
  status_interval_s: 1.0

axes:
  - name: shoulder
    torque_limit_nm: 200.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 10.0
    jerk_limit_rad_s3: 100.0
    position_min_rad: -3.2
    position_max_rad: 3.2
    friction: {coulomb_nm: 2.0, static_nm: 2.5, stribeck_velocity_rad_s: 0.05, viscous_nm_s: 0.5}
  - name: elbow
    torque_limit_nm: 200.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 10.0
    jerk_limit_rad_s3: 100.0
    position_min_rad: -3.2
    position_max_rad: 3.2
    friction: {coulomb_nm: 0.5, static_nm: 0.6, stribeck_velocity_rad_s: 0.05, viscous_nm_s: 0.1}

buses:
  - name: sim0
    plant: rigid_2link
    substeps: 2        # RK4 at 16 kHz
    axes: [shoulder, elbow]

groups:
  - name: arm
    axes: [shoulder, elbow]
    velocity_filter_hz: 400.0
    pid:
      anti_windup: conditional
      gains:
        - {kp: 7987.5, ki: 79875.0, kd: 266.25}
        - {kp: 225.0, ki: 2250.0, kd: 7.5}

program:
  group: arm
  waypoints:
    - [0.0, 0.0]
    - [1.5, -1.0]
    - [-1.0, 1.5]
  move_time_s: 1.0
  dwell_s: 0.2
