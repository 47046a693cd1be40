# The thesis's head-margin sweep: how close may the offset follower's safety margin ahead of it
# get before the formation breaks? head_margin from 0.40 m down to 0.10 m by 0.05 m (7 values)
# over 10 seeds = 70 runs on the offset Eight. A run breaks when a robot collides, when the two
# robots come closer than 0.3 m, or when the formation never finishes the path.
name: headmargin
base: ../scenarios/eight_offset.yaml
sweep:
  grid:
    robots.follower.controller.head_margin: {start: 0.40, stop: 0.10, step: -0.05}
seeds: 10
break:
  timeout: 600          # s of wall time per run
  collision: true
  never_finished: true
  metrics:
    - {metric: follower/min_separation, below: 0.3}   # m
