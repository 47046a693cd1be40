# The thesis's explanation of its 25 cm headMargin limit, put to the test (issue 10): "the value
# is mainly limited by the implementation of the used path library". ROS path followers end a
# path once the robot is within a goal tolerance of its last point (nav2's xy_goal_tolerance,
# 0.25 m by default), and a follower whose path is its leader's points so far reaches that end
# whenever it catches up. formsim's end-of-path model (`goal_tolerance`, docs/controllers.md)
# does that: the path ends for good, the follower stops short and the run breaks as
# stalled_at_track_end. This is experiments/headmargin.yaml (same noise, jitter, loss, seeds and
# criteria) with the model on the follower: two modes x two tolerances. 2 x 2 x 7 x 10 = 280 runs.
name: headmargin_goal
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
    robots.follower.controller.goal_mode: [end, wait]
    robots.follower.controller.goal_tolerance: [0.05, 0.25]
    robots.follower.controller.head_margin: {start: 0.40, stop: 0.10, step: -0.05}
seeds: 10
break:
  timeout: 600          # s of wall time per run
  never_finished: true
  metrics:
    - {metric: follower/min_separation, below: 0.3, cause: collision}             # m
    - {metric: follower/formation_error_mean, above: 1.5, cause: lost_formation}  # m
