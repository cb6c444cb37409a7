# The compliant-sensor cell (docs/compliant.md) run by motiond: a 3-axis gantry whose drives are
# position-controlled servos (a P position loop at K_v = 50 1/s around a PI velocity loop, behind
# a command interface that delays each command by 3 cycles), a 6-D compliant mount at the flange
# carrying a 4 kg tool, the sensor's displacement s_a in the process image, and a table 5 mm
# below the tool point at the start. The group's law is the pose-based force law with the
# feedforward the study learned on this cell (learned/compliant_gantry.yaml, written by
# `motion-sim compliant --save`): the program moves the tool point 0.2 m up and back along z in
# 0.4 s legs (the study's back-and-forth path), and `motionctl force --axis z --target 40` then
# presses the tool on the table with 40 N.
clock: real
rt:
  period_us: 4000  # the cell's command interface (250 Hz); the feedforward file is for this period
axes:
  # Positions in m (prismatic axes). The following error is judged against the delayed reference
  # the law tracks (docs/compliant.md, "In the daemon"): what remains is the tool's own swing.
  - name: x
    torque_limit_nm: 3000.0      # N: the servo's force limit (the law commands positions)
    velocity_limit_rad_s: 2.0    # m/s
    acceleration_limit_rad_s2: 20.0
    jerk_limit_rad_s3: 500.0
    position_min_rad: 0.0
    position_max_rad: 0.8
    following_error_limit_rad: 0.02
    initial_position_rad: 0.4
  - name: y
    torque_limit_nm: 3000.0
    velocity_limit_rad_s: 2.0
    acceleration_limit_rad_s2: 20.0
    jerk_limit_rad_s3: 500.0
    position_min_rad: 0.0
    position_max_rad: 0.6
    following_error_limit_rad: 0.02
    initial_position_rad: 0.3
  - name: z
    torque_limit_nm: 3000.0
    velocity_limit_rad_s: 2.0
    acceleration_limit_rad_s2: 20.0
    jerk_limit_rad_s3: 500.0
    position_min_rad: 0.4
    position_max_rad: 0.9
    following_error_limit_rad: 0.02
    initial_position_rad: 0.5
buses:
  - name: sim0
    backend: sim
    plant: compliant_gantry
    axes: [x, y, z]
    environment:
      planes:
        # The table: 2e6 N/m, damped at 0.2 of critical for the tool's 4 kg (2 * 0.2 * sqrt(k m)),
        # its surface 5 mm below the tool point hanging at rest at the start (z = 0.349 m).
        - point_m: [0.0, 0.0, 0.344]
          normal: [0.0, 0.0, 1.0]
          stiffness_n_m: 2000000.0
          damping_n_s_m: 1131.4
          friction_coefficient: 0.2
groups:
  - name: gantry
    axes: [x, y, z]
    law: compliant_force
    velocity_filter_hz: 50.0  # below the 125 Hz Nyquist frequency of the 4 ms period
    feedforward: learned/compliant_gantry.yaml
    compliant_force:
      # What the controller believes of the table: 1.5 times softer than it is (the study's
      # belief). With f_d the approach speed lets the impact peak at 0.2 f_d on it.
      object_stiffness_n_m: 1333333.0
      impact_fraction: 0.2
program:
  group: gantry
  waypoints:
    - [0.4, 0.3, 0.7]
    - [0.4, 0.3, 0.5]
  move_time_s: 0.4
  dwell_s: 0.3
  repeat: true
