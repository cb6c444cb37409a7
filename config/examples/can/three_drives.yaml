# Three CiA 402 servo drives on one CANopen bus at 500 Hz (SYNC every cycle): two in cyclic
# synchronous torque (the law's torque goes to the drive), one in cyclic synchronous position
# (the drive closes its own loop on the reference). At 1 kHz these three standard mappings would
# need 107 % of 1 Mbit/s; the config check refuses that and says that two axes fit.
# Try it on vcan with simulated drives:
#   build/bin/motion-drive-sim --interface vcan0 --node-id 1 --node-id 2 --node-id 3 &
#   build/bin/motiond --config config/examples/can/three_drives.yaml
# (vcan needs a kernel with CAN; tests/hil/run_hil.sh shows how under user-mode Linux).
clock: real
rt:
  period_us: 2000
  shift_us: 300
axes:
  - name: x
    torque_limit_nm: 5.0
    velocity_limit_rad_s: 20.0
    acceleration_limit_rad_s2: 200.0
    jerk_limit_rad_s3: 5000.0
    position_min_rad: -60.0
    position_max_rad: 60.0
    following_error_limit_rad: 0.5
    encoder_counts_per_rev: 4096
    can: {node_id: 1, mode: cst, rated_torque_mnm: 1000, heartbeat_producer_ms: 20, heartbeat_consumer_ms: 100}
  - name: y
    torque_limit_nm: 5.0
    velocity_limit_rad_s: 20.0
    acceleration_limit_rad_s2: 200.0
    jerk_limit_rad_s3: 5000.0
    position_min_rad: -60.0
    position_max_rad: 60.0
    following_error_limit_rad: 0.5
    encoder_counts_per_rev: 4096
    can: {node_id: 2, mode: cst, rated_torque_mnm: 1000, heartbeat_producer_ms: 20, heartbeat_consumer_ms: 100}
  - name: z
    torque_limit_nm: 5.0
    velocity_limit_rad_s: 20.0
    acceleration_limit_rad_s2: 200.0
    jerk_limit_rad_s3: 5000.0
    position_min_rad: -60.0
    position_max_rad: 60.0
    following_error_limit_rad: 0.5
    encoder_counts_per_rev: 4096
    can: {node_id: 3, mode: csp, rated_torque_mnm: 1000, heartbeat_producer_ms: 20, heartbeat_consumer_ms: 100}
buses:
  - name: can0
    backend: canopen
    interface: vcan0
    bitrate_bps: 1000000
    master_heartbeat_ms: 10
    drive_consumer_time_ms: 100
    boot_timeout_ms: 3000
    axes: [x, y, z]
groups:
  - name: xyz
    axes: [x, y, z]
    law: pid
    pid:
      gravity_feedforward: false
      gains:
        - {kp: 20.0, ki: 0.0, kd: 0.5}
        - {kp: 20.0, ki: 0.0, kd: 0.5}
        - {kp: 20.0, ki: 0.0, kd: 0.5}
program:
  group: xyz
  waypoints:
    - [3.0, -3.0, 6.0]
    - [0.0, 0.0, 0.0]
  move_time_s: 2.0
  dwell_s: 0.5
