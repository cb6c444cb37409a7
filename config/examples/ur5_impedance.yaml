# The UR5-like arm of ../robots/ur5.urdf pressing on a table under Cartesian impedance: the tool
# point (the last link's frame, the flange) behaves as M_d x̃̈ + B_d x̃̇ + K_d x̃ = F_ext per task
# axis. The program moves the reference 5 mm behind the table's surface (3 mm below the start),
# so the tool rests on it with the series-spring force K_d k_env δ / (K_d + k_env); a force
# target (`motionctl force --axis z --target 15`) then regulates the contact force instead.
# The law's model is the robot file's (the plant's own); the joints' Coulomb friction is left
# at zero so the rest pose is the law's (viscous friction does not act at rest).
clock: real
rt:
  period_us: 1000
axes:
  - name: shoulder_pan
    torque_limit_nm: 150.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.2
    initial_position_rad: 0.0
    friction: {viscous_nm_s: 0.2}
  - name: shoulder_lift
    torque_limit_nm: 150.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.2
    initial_position_rad: -1.2
    friction: {viscous_nm_s: 0.2}
  - name: elbow
    torque_limit_nm: 150.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.2
    initial_position_rad: 1.6
    friction: {viscous_nm_s: 0.2}
  - name: wrist_1
    torque_limit_nm: 28.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.2
    initial_position_rad: -1.97
    friction: {viscous_nm_s: 0.05}
  - name: wrist_2
    torque_limit_nm: 28.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.2
    initial_position_rad: -1.5707963267948966
    friction: {viscous_nm_s: 0.05}
  - name: wrist_3
    torque_limit_nm: 28.0
    velocity_limit_rad_s: 3.0
    acceleration_limit_rad_s2: 8.0
    jerk_limit_rad_s3: 80.0
    position_min_rad: -6.2
    position_max_rad: 6.2
    following_error_limit_rad: 0.2
    initial_position_rad: 0.0
    friction: {viscous_nm_s: 0.05}
buses:
  - name: sim0
    backend: sim
    plant: chain
    robot: ../robots/ur5.urdf
    substeps: 10
    axes: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]
    environment:
      planes:
        # The table, 3 mm below the tool point at the start: k_env = 2e4 N/m. Friction is
        # regularised at 0.05 m/s: the sensed friction force is fed back through M_d⁻¹ like the
        # spring, so its slope μ F_n / v_s stays inside the sampled loop's rule too.
        - point_m: [0.61, 0.109, 0.3295]
          normal: [0.0, 0.0, 1.0]
          stiffness_n_m: 20000.0
          damping_n_s_m: 50.0
          friction_coefficient: 0.3
          friction_velocity_m_s: 0.05
      sensor:
        force_noise_n: [0.1, 0.1, 0.1]
        torque_noise_nm: [0.005, 0.005, 0.005]
        force_bias_n: [1.0, -0.6, 2.0]
        torque_bias_nm: [0.05, 0.02, -0.03]
        force_range_n: 500.0
        torque_range_nm: 50.0
        cutoff_hz: 200.0
        seed: 7
        tare_samples: 100
groups:
  - name: arm
    axes: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]
    law: impedance
    impedance:
      # zeta = 0.7 on every axis: B = 2 zeta sqrt(K M). rho*T = max(sqrt(K/M), B/M) T: 0.036 on
      # x, y, z and 0.044 on rx, ry, rz, well inside 0.1 at 1 ms.
      x: {inertia: 3.0, damping: 108.4, stiffness: 2000.0}
      y: {inertia: 3.0, damping: 108.4, stiffness: 2000.0}
      z: {inertia: 3.0, damping: 108.4, stiffness: 2000.0}
      rx: {inertia: 0.05, damping: 2.2, stiffness: 50.0}
      ry: {inertia: 0.05, damping: 2.2, stiffness: 50.0}
      rz: {inertia: 0.05, damping: 2.2, stiffness: 50.0}
      wrench: sensor
      force_bandwidth_rad_s: 2.0
program:
  group: arm
  waypoints:
    - [0.0, -1.1925008600, 1.6114939830, -1.9889931230, -1.5707963267948966, 0.0]
  move_time_s: 2.0
  dwell_s: 0.5
  repeat: false
