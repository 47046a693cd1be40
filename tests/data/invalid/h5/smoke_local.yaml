# The smoke experiment (experiments/smoke.yaml) with its base scenario copied beside it: the
# h5 cases run it in {tmp}, so that the files it writes do not depend on the checkout's path.
name: smoke
base: s.yaml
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
