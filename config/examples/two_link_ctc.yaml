# The 2-link arm under computed torque with friction feedforward: the law's model is the
# plant's (exact), so each joint's error follows e'' + 2 zeta wn e' + wn^2 e = 0 up to friction
# and encoder quantisation. Gains from the closed-loop poles: Kp = wn^2, Kd = 2 zeta wn.
clock: real
axes:
  - name: shoulder
    torque_limit_nm: 200.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 10.0
    jerk_limit_rad_s3: 100.0
    position_min_rad: -3.2
    position_max_rad: 3.2
    following_error_limit_rad: 0.2
    friction: {coulomb_nm: 2.0, static_nm: 2.5, stribeck_velocity_rad_s: 0.05, viscous_nm_s: 0.5}
  - name: elbow
    torque_limit_nm: 200.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 10.0
    jerk_limit_rad_s3: 100.0
    position_min_rad: -3.2
    position_max_rad: 3.2
    following_error_limit_rad: 0.2
    friction: {coulomb_nm: 0.5, static_nm: 0.6, stribeck_velocity_rad_s: 0.05, viscous_nm_s: 0.1}
buses:
  - {name: sim0, backend: sim, plant: rigid_2link, substeps: 10, axes: [shoulder, elbow]}
groups:
  - name: arm
    axes: [shoulder, elbow]
    law: ctc
    friction_feedforward: true
    ctc:
      gains:
        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}
        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}
program:
  group: arm
  waypoints:
    - [1.0, -1.2]
    - [-0.5, 0.8]
    - [0.0, 0.0]
  move_time_s: 1.5
  dwell_s: 0.3
