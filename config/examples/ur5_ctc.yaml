# A UR5-like 6-axis arm, its dynamics from ../robots/ur5.urdf (RNEA), simulated on one bus and
# controlled by computed torque with friction feedforward. The laws' model is the plant's own
# file (no group `model:`), and the feedforward the axes' friction: the law knows the machine
# exactly. tests/integration/model_mismatch_test.cpp runs it against a heavier arm instead.
clock: real
axes:
  - name: shoulder_pan
    torque_limit_nm: 150.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.1
    friction: {coulomb_nm: 0.5, viscous_nm_s: 0.2}
  - name: shoulder_lift
    torque_limit_nm: 150.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.1
    friction: {coulomb_nm: 0.5, viscous_nm_s: 0.2}
  - name: elbow
    torque_limit_nm: 150.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.1
    friction: {coulomb_nm: 0.5, viscous_nm_s: 0.2}
  - name: wrist_1
    torque_limit_nm: 28.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.1
    friction: {coulomb_nm: 0.1, viscous_nm_s: 0.05}
  - name: wrist_2
    torque_limit_nm: 28.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.1
    friction: {coulomb_nm: 0.1, viscous_nm_s: 0.05}
  - name: wrist_3
    torque_limit_nm: 28.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.1
    friction: {coulomb_nm: 0.1, viscous_nm_s: 0.05}
buses:
  - name: sim0
    backend: sim
    plant: chain
    robot: ../robots/ur5.urdf
    substeps: 5
    axes: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]
groups:
  - name: arm
    axes: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]
    law: ctc
    friction_feedforward: true
    ctc:
      gains:
        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}
        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}
        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}
        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}
        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}
        - {natural_frequency_rad_s: 40.0, damping_ratio: 1.0}
program:
  group: arm
  waypoints:
    - [0.5, -0.5, 0.5, 0.3, 0.3, 0.3]
    - [-0.5, -1.0, 1.0, -0.3, 0.2, -0.3]
    - [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  move_time_s: 2.0
  dwell_s: 0.3
