clock: sim
clock: real
log: {level: verbose, status_interval_s: -1}
