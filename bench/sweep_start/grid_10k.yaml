# 10,000 parameter combinations (100 speeds x 100 look-ahead distances) of the single-robot
# Eight, for timing how long `formsim sweep` takes to start its first run (issue 22: within
# 1 s). Runs are 0.05 simulated seconds, so the first one ends right after it starts.
# time_first_run.sh times it; see bench/sweep_start/README.md.
name: grid_10k
base: ../../scenarios/eight_single.yaml
set:
  duration: 0.05
sweep:
  grid:
    robots.solo.controller.speed: {start: 0.1, stop: 0.595, step: 0.005}
    robots.solo.controller.h: {start: 2.0, stop: 6.95, step: 0.05}
seeds: 2
