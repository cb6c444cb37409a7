# The delta report's robot and circle in motiond: the delta-3 of ../robots/delta3.yaml simulated
# on one bus (RK4 of the rigid model by virtual work, model (b), with the axes' friction), under
# computed torque on model (b) from the same file. The program moves the arms from home (upper
# arms horizontal) to the circle's start, then traces the report's circle (radius 0.1 m about
# (0, 0, -0.6) m, x = r sin, y = r cos) once a revolution, rest to rest (quintic), through the
# delta's IK every cycle, dwells, and traces it again.
#
# Gains from the closed-loop poles: Kp = wn^2, Kd = 2 zeta wn, zeta = 1. The law does not know
# the friction (no friction_feedforward), so each joint's error obeys
#   e'' + 2 wn e' + wn^2 e = (M^-1 tau_f)_i,
# whose impulse response t e^(-wn t) is positive: |e_i| <= sup |(M^-1 tau_f)_i| / wn^2, and
# the tool point leaves the circle by at most |J| |e| (tests/integration/delta_circle_test.cpp
# derives the bound along the circle and holds the run to it). With B = 0.1 N m s/rad,
# wn = 40 rad/s puts the rule near 2e-3 rad per joint and a few millimetres at the tool point;
# the following-error limit, 0.1 rad, stays far above it.
clock: real
axes:
  - name: arm0
    torque_limit_nm: 3.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 10.0
    jerk_limit_rad_s3: 100.0
    position_min_rad: -1.5
    position_max_rad: 1.2
    following_error_limit_rad: 0.1
    friction: {viscous_nm_s: 0.1}
  - name: arm1
    torque_limit_nm: 3.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 10.0
    jerk_limit_rad_s3: 100.0
    position_min_rad: -1.5
    position_max_rad: 1.2
    following_error_limit_rad: 0.1
    friction: {viscous_nm_s: 0.1}
  - name: arm2
    torque_limit_nm: 3.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 10.0
    jerk_limit_rad_s3: 100.0
    position_min_rad: -1.5
    position_max_rad: 1.2
    following_error_limit_rad: 0.1
    friction: {viscous_nm_s: 0.1}
buses:
  - name: sim0
    backend: sim
    plant: delta3
    robot: ../robots/delta3.yaml
    substeps: 10
    axes: [arm0, arm1, arm2]
groups:
  - name: delta
    axes: [arm0, arm1, arm2]
    law: ctc
    ctc:
      gains:
        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}
        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}
        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}
program:
  group: delta
  circle:
    centre_m: [0.0, 0.0, -0.6]
    radius_m: 0.1
    normal: [0.0, 0.0, -1.0]
    start_direction: [0.0, 1.0, 0.0]
    time_law: quintic
    duration_s: 6.283185307179586
  move_time_s: 1.0
  dwell_s: 0.5
