# Where the thesis's offset-follower effects appear (issue 10): the Eight's radius from 0.9 m to
# 1.6 m, with and without the safety check, from the thesis's P(0,0) start
# (scenarios/eight_offset_origin.yaml) and from eight_offset.yaml's start behind-left of it. The thesis gives no radius; its two observations - the
# follower waits for the leader at the 300 deg curve, and without the safety check the robots come
# within 0.1 m - need the formation points of the inner curves to fall near the leader's path,
# i.e. a radius not much above |O| = 1.41 m. Read follower/wait_time_steady (the waits on the
# move) and follower/min_separation_steady (the nearest approach on the move). The offset
# follower is chaotic, so each point is an ensemble: both robots steer on wheel odometry with
# encoder noise (as in experiments/headmargin.yaml), 10 seeds. 2 x 8 x 2 x 10 = 320 runs.
name: radius
base: ../scenarios/eight_offset_origin.yaml
set:
  robots.leader.localization: odometry
  robots.follower.localization: odometry
  robots.leader.encoders.noise_density: 0.00055
  robots.follower.encoders.noise_density: 0.00055
sweep:
  grid:
    robots.follower.start: [[0.0, 0.0, 0.7853981633974483], [-0.4, 1.2, 0.7853981633974483]]
    robots.leader.path.radius: {start: 0.9, stop: 1.6, step: 0.1}
    robots.follower.controller.safety: [true, false]
seeds: 10
break:
  never_finished: true
  metrics:
    - {metric: follower/formation_error_mean, above: 1.5, cause: lost_formation}  # m
