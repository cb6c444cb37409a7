# The delta-3 of the delta report, as motiond's simulated plant sees it (the truth). Lengths:
# the report's published geometry (base radius 1, platform radius 0.1, upper arm 1, forearm 3
# units) at 0.2 m per unit, which puts its upper arms' centres of mass (0.11-0.15 m) on arms
# of 0.2 m. Upper arm: the report's "actual" m = 0.15 kg, r = 0.15 m, B = 0.1 N m s/rad, with
# I = m r^2 as the report takes it. Platform 0.1 kg (the report's end-effector mass); forearms
# (massless in the report) 0.05 kg each, half lumped at each end.
# Convention (control/kinematics/delta3_geometry.hpp): base frame at the centre of the base,
# z up; arm i at 2*pi*i/3 from +x; theta from the horizontal, positive up.
kind: delta3
name: report_delta
base_radius_m: 0.2
platform_radius_m: 0.02
upper_arm_m: 0.2
forearm_m: 0.6
joint_min_rad: -1.5
joint_max_rad: 1.2
singularity_threshold: 0.05
upper_arm_mass_kg: 0.15
upper_arm_com_m: 0.15
upper_arm_inertia_kgm2: 0.003375
forearm_mass_kg: 0.05
forearm_elbow_share: 0.5
platform_mass_kg: 0.1
payload_kg: 0.0
gravity_m_s2: 9.81
effort_limit_nm: 3.0
friction:
  viscous_nm_s: 0.1
  coulomb_nm: 0.0
