<?xml version="1.0"?>
<!-- The planar 2-link arm of the flexible-joint study (control/models/two_link_arm.hpp) as a
     rigid chain, links as thin rods. The base is rolled by 90° so the joints turn about the
     horizontal and q1 is measured from the horizontal against gravity along −z.
     Link 1 carries the rotor of motor 2 (2 kg at its tip): m = 10 + 2 kg, centre of mass
     (10·0.25 + 2·0.5)/12 m, izz = i1 + m1 d1² + mr2 L1² − m c² = 0.3125 kg m². The rotor
     inertias (Jm1, Jm2) are joint armatures, which URDF cannot express: see two_link.yaml. -->
<robot name="two_link">
  <link name="base"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="200" velocity="3"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.29166666666666669 0 0" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.3125" iyz="0" izz="0.3125"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="100" velocity="3"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.010416666666666666" iyz="0" izz="0.010416666666666666"/>
    </inertial>
  </link>
  <joint name="tool" type="fixed">
    <parent link="forearm"/>
    <child link="tool0"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>
