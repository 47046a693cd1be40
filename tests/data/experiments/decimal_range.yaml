# A tiny sweep of experiments/headmargin.yaml's range spelling (0.40 down by -0.05), 1 simulated
# second per run: tests/batch and tests/analysis select head_margin == 0.35 from its sweep file.
name: decimal_range
base: ../../../scenarios/eight_offset.yaml
set:
  duration: 1
sweep:
  grid:
    robots.follower.controller.head_margin: {start: 0.40, stop: 0.30, step: -0.05}
seeds: 2
