---
clock: sim
---
clock: real
