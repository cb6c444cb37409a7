<?xml version="1.0"?>
<!-- The "true" UR5-like arm for identification studies: the kinematics of ur5.urdf, but a
     different machine from what ur5.urdf claims, as a real arm differs from its data sheet:
       - every link 15 % heavier than in ur5.urdf (mass and inertia), its centre of mass moved
         by up to 2 cm;
       - a 1.5 kg payload (a 10 cm cube) fixed 6 cm beyond the tool flange;
       - joint friction as <dynamics friction damping> (Coulomb N m, viscous N m s/rad):
         2.0/1.2 on the three large joints, 0.6/0.25 on the wrists (ur5.urdf has none).
     motion-ident's study runs this as the simulated plant and ur5.urdf as the controller's model.
     What follows is ur5.urdf's description of the kinematics:
     A UR5-like 6-DoF arm. Kinematics from the published UR5 DH parameters
     (d1 = 0.089159, a2 = 0.425, a3 = 0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 m) in the
     usual zero-offset layout with shoulder and elbow offsets; link masses from the data sheet
     (3.7, 8.393, 2.275, 1.219, 1.219, 0.1879 kg), inertias as uniform cylinders.
     The base's own mass is carried by the fixed base and does not enter the dynamics; the tool
     flange is a fixed, massless frame. -->
<robot name="ur5_loaded">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.00443333156" ixy="0" ixz="0" iyy="0.00443333156" iyz="0" izz="0.0072"/>
    </inertial>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="150" velocity="3.15"/>
    <dynamics damping="1.2" friction="2"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0.01 -0.015 0" rpy="0 0 0"/>
      <mass value="4.255"/>
      <inertia ixx="0.0118076203" ixy="0" ixz="0" iyy="0.0118076203" iyz="0" izz="0.007659"/>
    </inertial>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="150" velocity="3.15"/>
    <dynamics damping="1.2" friction="2"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0 0.02 0.27" rpy="0 0 0"/>
      <mass value="9.65195"/>
      <inertia ixx="0.260924277" ixy="0" ixz="0" iyy="0.260924277" iyz="0" izz="0.01737351"/>
    </inertial>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="150" velocity="3.15"/>
    <dynamics damping="1.2" friction="2"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="0.015 0 0.27" rpy="0 0 0"/>
      <mass value="2.61625"/>
      <inertia ixx="0.0568598106" ixy="0" ixz="0" iyy="0.0568598106" iyz="0" izz="0.00470925"/>
    </inertial>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="28" velocity="3.2"/>
    <dynamics damping="0.25" friction="0.6"/>
  </joint>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 0.083 0.01" rpy="0 0 0"/>
      <mass value="1.40185"/>
      <inertia ixx="0.00294388373" ixy="0" ixz="0" iyy="0.00252333" iyz="0" izz="0.00294388373"/>
    </inertial>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.2832" upper="6.2832" effort="28" velocity="3.2"/>
    <dynamics damping="0.25" friction="0.6"/>
  </joint>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0.01 0 0.07965" rpy="0 0 0"/>
      <mass value="1.40185"/>
      <inertia ixx="0.00294388373" ixy="0" ixz="0" iyy="0.00294388373" iyz="0" izz="0.00252333"/>
    </inertial>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="28" velocity="3.2"/>
    <dynamics damping="0.25" friction="0.6"/>
  </joint>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0.07 0.01" rpy="0 0 0"/>
      <mass value="0.216085"/>
      <inertia ixx="9.70646e-05" ixy="0" ixz="0" iyy="0.000151915" iyz="0" izz="9.70646e-05"/>
    </inertial>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="tool0"/>
  <joint name="payload_joint" type="fixed">
    <parent link="tool0"/>
    <child link="payload"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
  <link name="payload">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0025" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0025"/>
    </inertial>
  </link>
</robot>
