# The 2-link arm under Slotine-Li adaptive computed torque: per-joint torque scale and constant
# bias are estimated on line (the regressor of the delta report's cases). K on the sliding
# variable r = e' + lambda e is K = 2 J lambda with J each joint's inertia at the home pose
# (shoulder 2.96 kg m^2, elbow 0.083 kg m^2), so the r-loop has the bandwidth 2 lambda.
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
    law: adaptive_ctc
    adaptive_ctc:
      gains:
        - {lambda_rad_s: 20.0, k_nm_s: 118.4}
        - {lambda_rad_s: 20.0, k_nm_s: 3.33}
      adaptation_gain: 0.5
program:
  group: arm
  waypoints:
    - [1.0, -1.2]
    - [-0.5, 0.8]
    - [0.0, 0.0]
  move_time_s: 1.5
  dwell_s: 0.3
