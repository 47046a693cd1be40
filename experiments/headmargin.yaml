# The thesis's head-margin sweep (3.3.2, "Variable Optimization"): the offset follower's
# head_margin from 0.40 m down to 0.10 m by 0.05 m (7 values) over 10 seeds = 70 runs on the
# offset Eight. The thesis lowered it "until the experiment breaks" (smallest working value:
# 0.25 m). Its runs were repeated on real robots; here the seeds vary what differs between
# repetitions: both robots steer on noisy wheel odometry (1 % per wheel) and the link has
# jitter and 2 % loss. A run breaks when the bodies overlap deeply (centres nearer than 0.3 m;
# the footprints are 0.58 m x 0.52 m), when the formation falls apart (mean distance to the
# optimal point above 1.5 m) or when it never finishes the path. Grazing contacts are counted
# in follower/collisions but do not break a run.
name: headmargin
base: ../scenarios/eight_offset.yaml
set:
  robots.leader.localization: odometry
  robots.follower.localization: odometry
  robots.leader.encoders.noise_density: 0.00055
  robots.follower.encoders.noise_density: 0.00055
  network.jitter: 2
  network.loss: 0.02
sweep:
  grid:
    robots.follower.controller.head_margin: {start: 0.40, stop: 0.10, step: -0.05}
seeds: 10
break:
  timeout: 600          # s of wall time per run
  never_finished: true
  metrics:
    - {metric: follower/min_separation, below: 0.3, cause: collision}             # m
    - {metric: follower/formation_error_mean, above: 1.5, cause: lost_formation}  # m
