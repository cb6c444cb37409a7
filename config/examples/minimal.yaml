# The smallest valid config: only the required keys, everything else at its default
# (see config/README.md). Without a program section the arm is held where it starts.
axes:
  - name: shoulder
    torque_limit_nm: 200
    velocity_limit_rad_s: 3
    position_min_rad: -3.2
    position_max_rad: 3.2
  - name: elbow
    torque_limit_nm: 200
    velocity_limit_rad_s: 3
    position_min_rad: -3.2
    position_max_rad: 3.2
buses:
  - name: sim0
    axes: [shoulder, elbow]
groups:
  - name: arm
    axes: [shoulder, elbow]
    pid:
      gains:
        - {kp: 7987.5}
        - {kp: 225.0}
