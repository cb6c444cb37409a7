# The same arm as two_link.urdf, in motiond's chain format. Add `armature: <kg m²>` to a joint
# for a reflected rotor inertia (the foundation model's Jm1 = 1.333 kg m², Jm2 = 0.0521 kg m²).
name: two_link
gravity: [0, 0, -9.81]
joints:
  - name: shoulder
    type: revolute
    origin: {xyz: [0, 0, 0], rpy: [1.5707963267948966, 0, 0]}
    axis: [0, 0, 1]
    effort_limit: 200
    velocity_limit: 3
    link:
      name: upper_arm
      mass: 12
      com: [0.29166666666666669, 0, 0]
      inertia: {ixx: 0.001, iyy: 0.3125, izz: 0.3125, ixy: 0, ixz: 0, iyz: 0}
  - name: elbow
    type: revolute
    origin: {xyz: [0.5, 0, 0], rpy: [0, 0, 0]}
    axis: [0, 0, 1]
    effort_limit: 100
    velocity_limit: 3
    link:
      name: forearm
      mass: 0.5
      com: [0.25, 0, 0]
      inertia: {ixx: 0.0001, iyy: 0.010416666666666666, izz: 0.010416666666666666, ixy: 0, ixz: 0, iyz: 0}
