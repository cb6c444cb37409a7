# Two CiA 402 servo drives on one EtherCAT segment at 1 kHz, with distributed clocks: the loop
# sleeps on a clock steered to the segment's reference clock, and every drive latches its inputs
# and applies its targets at its SYNC0, 200 us after t_k. Drive 0 runs cyclic synchronous
# position (it closes its own loop on the reference), drive 1 cyclic synchronous torque
# (computed torque on its inertia, 0.01 kg m^2: Kp = wn^2, Kd = 2 zeta wn with wn = 30 rad/s,
# zeta = 1, well inside the 1 kHz loop, wn*T = 0.03).
# Try it on simulated slaves across a veth pair (root; tests/netns/veth_pair.cpp does the same):
#   ip netns add ecat-m; ip netns add ecat-s
#   ip link add ecat0 netns ecat-m type veth peer name ecat1 netns ecat-s
#   ip -n ecat-m link set ecat0 up; ip -n ecat-s link set ecat1 up
#   ip netns exec ecat-s build/bin/motion-ecat-sim --interface ecat1 --slaves 2 &
#   ip netns exec ecat-m build/bin/motiond --config config/examples/ethercat/two_drives.yaml
clock: real
rt:
  period_us: 1000
axes:
  - name: a0
    torque_limit_nm: 3.0
    velocity_limit_rad_s: 20.0
    acceleration_limit_rad_s2: 200.0
    jerk_limit_rad_s3: 5000.0
    position_min_rad: -30.0
    position_max_rad: 30.0
    following_error_limit_rad: 0.2
    inertia_kgm2: 0.01
    ethercat: {position: 0, vendor_id: 0x00000C0D, product_code: 0x00000402, mode: csp}
  - name: a1
    torque_limit_nm: 3.0
    velocity_limit_rad_s: 20.0
    acceleration_limit_rad_s2: 200.0
    jerk_limit_rad_s3: 5000.0
    position_min_rad: -30.0
    position_max_rad: 30.0
    following_error_limit_rad: 0.2
    inertia_kgm2: 0.01
    ethercat: {position: 1, vendor_id: 0x00000C0D, product_code: 0x00000402, mode: cst}
buses:
  - name: ecat0
    backend: ethercat
    interface: ecat0
    sync0_shift_us: 200
    lost_frame_limit: 3
    wkc_error_limit: 3
    axes: [a0, a1]
groups:
  - name: pair
    axes: [a0, a1]
    law: ctc
    ctc:
      gains:
        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}
        - {natural_frequency_rad_s: 30.0, damping_ratio: 1.0}
program:
  group: pair
  waypoints:
    - [2.0, -2.0]
    - [0.0, 0.0]
  move_time_s: 1.0
  dwell_s: 0.25
