axes:
  - {name: a, torque_limit_nm: .nan, velocity_limit_rad_s: -.inf, position_min_rad: 1, position_max_rad: 0}
buses:
  - {name: b, axes: [a, zz]}
groups:
  - {name: g, axes: [a], pid: {gains: []}}
program: {group: h, waypoints: [[9], [1, 2]]}
