# Every key the loader knows, each with a value other than its default (the test checks both);
# the PDO objects are [index, sub-index] in decimal, sub-indices made non-zero for that reason.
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
  ready_after_cycles: 50
  test_stall_after_cycles: 7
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
    inertia_kgm2: 0.02
    initial_position_rad: 0.25
    following_error_velocity_gain_s: 0.02
    velocity_fault_rad_s: 3.5
    drive_rated_torque_nm: 60.0
    can:
      node_id: 5
      mode: csp
      gear_ratio: 50.0
      rated_torque_mnm: 2500
      heartbeat_producer_ms: 25
      heartbeat_consumer_ms: 75
      abort_connection_option: 1
      rpdos: [[[24640, 1], [24698, 1]]]
      tpdos: [[[24641, 1], [24676, 1]], [[24684, 1], [24695, 1]]]
    ethercat:
      position: 0
      vendor_id: 3085
      product_code: 1026
      mode: cst
      gear_ratio: 3.0
      rated_torque_mnm: 1500
      rx_objects: [[24640, 1], [24688, 1]]
      tx_objects: [[24641, 1], [24676, 1]]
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
    inertia_kgm2: 0.5
    initial_position_rad: -0.5
    following_error_velocity_gain_s: 0.01
    velocity_fault_rad_s: 6.0
    drive_rated_torque_nm: 25.0
    can:
      node_id: 6
      mode: csv
      gear_ratio: 2.5
      rated_torque_mnm: 500
      heartbeat_producer_ms: 30
      heartbeat_consumer_ms: 90
      abort_connection_option: 2
      rpdos: [[[24640, 1], [24831, 1]]]
      tpdos: [[[24641, 1], [24676, 1]]]
    ethercat: {position: 1, vendor_id: 7, product_code: 9, mode: csv, gear_ratio: 0.5, rated_torque_mnm: 800,
               rx_objects: [[24640, 1], [24831, 1]], tx_objects: [[24641, 1], [24684, 1]]}
    friction: {coulomb_nm: 0.25, static_nm: 0.5, stribeck_velocity_rad_s: 0.2, viscous_nm_s: 0.05}
buses:
  - name: leg_bus
    backend: sim
    plant: rigid_2link
    substeps: 4
    sync_period_us: 125
    robot: robots/leg.urdf
    joint_stiffness_nm_rad: 5000.0
    interface: can1
    bitrate_bps: 500000
    master_heartbeat_ms: 20
    drive_consumer_time_ms: 150
    boot_timeout_ms: 2000
    stale_after_cycles: 5
    frame_error_limit: 7
    sync0_shift_us: 50
    lost_frame_limit: 4
    wkc_error_limit: 5
    watchdog_ms: 50
    axes: [hip, knee]
    environment:
      planes:
        - point_m: [0.1, 0.2, 0.3]
          normal: [0.6, 0.8, 0.0]
          stiffness_n_m: 10000.0
          damping_n_s_m: 20.0
          friction_coefficient: 0.2
          friction_velocity_m_s: 0.02
      sensor:
        force_noise_n: [0.1, 0.2, 0.3]
        torque_noise_nm: [0.01, 0.02, 0.03]
        force_bias_n: [1.0, -1.0, 2.0]
        torque_bias_nm: [0.1, -0.1, 0.2]
        force_range_n: 300.0
        torque_range_nm: 20.0
        cutoff_hz: 100.0
        seed: 9
        tare_samples: 10
groups:
  - name: leg
    axes: [hip, knee]
    law: pid
    velocity_filter_hz: 200
    friction_feedforward: true
    model: robots/leg_identified.urdf
    ctc:
      gains:
        - {natural_frequency_rad_s: 25.0, damping_ratio: 0.9}
        - {natural_frequency_rad_s: 35.0, damping_ratio: 1.1}
    robust_ctc:
      gains:
        - {lambda_rad_s: 12.0, k_nm_s: 60.0}
        - {lambda_rad_s: 14.0, k_nm_s: 8.0}
      rho: 2.0
      epsilon: 0.02
    adaptive_ctc:
      gains:
        - {lambda_rad_s: 16.0, k_nm_s: 70.0}
        - {lambda_rad_s: 18.0, k_nm_s: 9.0}
      adaptation_gain: 0.25
      torque_scale: false
      constant_bias: false
    impedance:
      x: {inertia: 2.0, damping: 80.0, stiffness: 1500.0}
      y: {inertia: 2.5, damping: 85.0, stiffness: 1600.0}
      z: {inertia: 3.5, damping: 90.0, stiffness: 1700.0}
      rx: {inertia: 0.04, damping: 2.0, stiffness: 40.0}
      ry: {inertia: 0.05, damping: 2.1, stiffness: 45.0}
      rz: {inertia: 0.06, damping: 2.2, stiffness: 48.0}
      wrench: none
      posture_frequency_rad_s: 4.0
      posture_damping_ratio: 0.8
      max_apparent_mass_kg: 50.0
      characteristic_length_m: 0.4
      force_bandwidth_rad_s: 1.5
      force_offset_limit_m: 0.04
      force_offset_rate_m_s: 0.02
      gain_ramp_s: 0.3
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
recorder:
  cycles: 500
  directory: /tmp/motiond-flight
estop:
  input_file: /tmp/motiond-estop
dds:
  enabled: false
  domain_id: 7
  participant_name: leg
  shared_memory: false
  udp_interfaces: [localhost, localhost]
  initial_peers: [localhost, localhost]
  state_decimation: 2
  state_batch: 5
  joint_states_rate_hz: 50.0
  stats_rate_hz: 2.0
  frame_id: base_link
  security:
    enabled: true
    pki_dir: /etc/motiond/pki
    identity: leg_controller
