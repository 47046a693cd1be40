# 400 parameter combinations (20 speeds x 20 look-ahead distances) of the single-robot Eight:
# grid_10k.yaml made small, for timing a whole sweep of 0.05 s runs (bench/sweep_start/README.md).
name: grid_400
base: ../../scenarios/eight_single.yaml
set:
  duration: 0.05
sweep:
  grid:
    robots.solo.controller.speed: {start: 0.1, stop: 0.575, step: 0.025}
    robots.solo.controller.h: {start: 2.0, stop: 6.75, step: 0.25}
seeds: 1
