"clock": !!str sim
rt: {period_us: !!int 1000, priority: "80", lock_memory: yes}
? [k]
: v
