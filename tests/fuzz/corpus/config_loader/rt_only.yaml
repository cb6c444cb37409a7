rt:
  period_us: 125
  shift_us: 40
