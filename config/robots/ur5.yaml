# The UR5-like arm of ur5.urdf in motiond's chain format (the fixed base and the massless
# tool flange of the URDF carry nothing into the dynamics and are left out).
name: ur5
gravity: [0, 0, -9.81]
joints:
  - name: shoulder_pan_joint
    type: revolute
    origin: {xyz: [0, 0, 0.089159], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    effort_limit: 150
    velocity_limit: 3.15
    link:
      name: shoulder_link
      mass: 3.7
      com: [0, 0, 0]
      inertia: {ixx: 0.010267495893, iyy: 0.010267495893, izz: 0.00666, ixy: 0, ixz: 0, iyz: 0}
  - name: shoulder_lift_joint
    type: revolute
    origin: {xyz: [0, 0.13585, 0], rpy: [0, 1.5707963267948966, 0]}
    axis: [0, 1, 0]
    effort_limit: 150
    velocity_limit: 3.15
    link:
      name: upper_arm_link
      mass: 8.393
      com: [0, 0, 0.28]
      inertia: {ixx: 0.22689067591, iyy: 0.22689067591, izz: 0.0151074, ixy: 0, ixz: 0, iyz: 0}
  - name: elbow_joint
    type: revolute
    origin: {xyz: [0, -0.1197, 0.425], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    effort_limit: 150
    velocity_limit: 3.15
    link:
      name: forearm_link
      mass: 2.275
      com: [0, 0, 0.25]
      inertia: {ixx: 0.049443313556, iyy: 0.049443313556, izz: 0.004095, ixy: 0, ixz: 0, iyz: 0}
  - name: wrist_1_joint
    type: revolute
    origin: {xyz: [0, 0, 0.39225], rpy: [0, 1.5707963267948966, 0]}
    axis: [0, 1, 0]
    effort_limit: 28
    velocity_limit: 3.2
    link:
      name: wrist_1_link
      mass: 1.219
      com: [0, 0.093, 0]
      inertia: {ixx: 0.0025598989, iyy: 0.0021942, izz: 0.0025598989, ixy: 0, ixz: 0, iyz: 0}
  - name: wrist_2_joint
    type: revolute
    origin: {xyz: [0, 0.093, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    effort_limit: 28
    velocity_limit: 3.2
    link:
      name: wrist_2_link
      mass: 1.219
      com: [0, 0, 0.09465]
      inertia: {ixx: 0.0025598989, iyy: 0.0025598989, izz: 0.0021942, ixy: 0, ixz: 0, iyz: 0}
  - name: wrist_3_joint
    type: revolute
    origin: {xyz: [0, 0, 0.09465], rpy: [0, 0, 0]}
    axis: [0, 1, 0]
    effort_limit: 28
    velocity_limit: 3.2
    link:
      name: wrist_3_link
      mass: 0.1879
      com: [0, 0.0650, 0]
      inertia: {ixx: 0.000084404, iyy: 0.0001321, izz: 0.000084404, ixy: 0, ixz: 0, iyz: 0}
