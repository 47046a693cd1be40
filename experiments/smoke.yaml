# A small, fast experiment on the single-robot Eight, used by tests/batch and as an example:
# 3 speeds x 2 look-ahead distances x 2 seeds = 12 runs of 4 simulated seconds each.
name: smoke
base: ../scenarios/eight_single.yaml
set:
  duration: 4
sweep:
  grid:
    robots.solo.controller.speed: {start: 0.2, stop: 0.3, step: 0.05}
    robots.solo.controller.h: [2.0, 3.0]
seeds: 2
break:
  collision: true
  metrics:
    - {metric: solo/distance_travelled, below: 0.9}   # breaks the slowest speed: 0.2 m/s x 4 s
