# tests/analysis: a small head-margin sweep on the offset Eight (the study of
# experiments/headmargin.yaml, 20 simulated seconds a run), 4 head margins x 2 follower speeds x
# 3 seeds = 24 runs, with every kind of run analysis/plot_sweep.py must tell apart:
# - failed: head_margin 0.10 comes with bonus 0.35, which the offset follower refuses at speed
#   0.3 ("must not exceed speed"); the sweep checks each value only with the other axis at its
#   first value (0.4), so those 3 runs fail when they start and the other 21 run;
# - broken: the bound below breaks some runs at the small head margins (the thesis lowered
#   headMargin "until the experiment breaks"), where the follower comes nearer the leader; the
#   first two head margins have no broken run;
# - ok with a NaN metric: at head_margin 0.30 the band (leader_margin) is 0 m wide, so the
#   follower never forms and time_to_formation is NaN in runs that are ok.
# speed_rule (a string) goes with the head margins, for a categorical x axis.
name: headmargin_small
base: ../../../scenarios/eight_offset.yaml
set:
  duration: 20
  robots.leader.localization: odometry
  robots.follower.localization: odometry
  robots.leader.encoders.noise_density: 0.00055
  robots.follower.encoders.noise_density: 0.00055
  network.jitter: 2
  network.loss: 0.02
sweep:
  zip:
    robots.follower.controller.head_margin: [0.40, 0.30, 0.20, 0.10]
    robots.follower.controller.bonus: [0.1, 0.1, 0.1, 0.35]
    robots.follower.controller.speed_rule: [thesis, thesis, along_track, along_track]
    robots.follower.controller.leader_margin: [0.1, 0.0, 0.1, 0.1]
  grid:
    robots.follower.controller.speed: [0.4, 0.3]
seeds: 3
break:
  metrics:
    - {metric: follower/min_separation, below: 1.205}   # m, cause metric_bound
