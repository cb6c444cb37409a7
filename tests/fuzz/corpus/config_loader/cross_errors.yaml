rt: {period_us: 1000, shift_us: 2000}
axes:
  - {name: a, torque_limit_nm: 1, velocity_limit_rad_s: 1, position_min_rad: 0, position_max_rad: 1}
buses:
  - {name: b, axes: [a, a]}
groups:
  - {name: g, axes: [x], pid: {gains: [{kp: .nan}]}}
