# The thesis's runs, written once. scripts/reproduce.sh runs every entry with `reproduce: true`
# (the default) into OUTDIR/<id>.h5, analysis/report.py reads those files by the same ids, and
# every run with a `regression:` mode is a regression case (`formsim regress
# tests/regression/cases.yaml`, generated from this file by `scripts/thesis_runs.py cases`;
# baseline tests/regression/baselines/<id>.csv). Read by scripts/thesis_runs.py, which checks
# the fields below; docs/regression.md and docs/guide.md ("Reproducing the thesis") explain it.
#
# Fields of a run:   id, scenario (path from the top of the checkout), set (--set overrides),
#                    seed (optional, else the scenario's), what (one line), thesis (the section,
#                    figure or number it reproduces), reproduce (default true), regression
#                    (how formsim regress compares it, absent when the run is no regression case).
# Fields of a sweep: the same with experiment instead of scenario, seeds (optional, --seeds N)
#                    and plots (x parameter and y metrics that reproduce.sh draws).
# Regression modes: `deterministic` (a stable closed loop: one run, every metric within a tight
# rule of tests/regression/tolerances.yaml) and `ensemble` (chaotic: the offset follower and every
# AMCL run; 20 seeds with 0.1 mm start jitter, mean and quantiles within k standard errors).
# Only runs can be regression cases (docs/regression.md says which is which and why).
runs:
  # 3.2.2: distance follower from P(0,0), both speed variants.
  - id: eight_distance.constant
    scenario: scenarios/eight_distance.yaml
    set: [robots.follower.controller.speed_control=constant]
    what: distance follower from P(0,0), constant speed
    thesis: "3.2.2, Figures 3.2 and 3.3; (3.5) error 0.137 m"
    regression: deterministic
  - id: eight_distance.hysteresis
    scenario: scenarios/eight_distance.yaml
    set: [robots.follower.controller.speed_control=hysteresis]
    what: distance follower from P(0,0), speed controller with hysteresis
    thesis: "3.2.2, Figures 3.2 and 3.3; (3.5) error 0.133 m"
    regression: deterministic
  # 3.2.2: start farther than d_target; the steady part from t = 20 s.
  - id: eight_distance_far.constant
    scenario: scenarios/eight_distance_far.yaml
    set: [robots.follower.controller.speed_control=constant, metrics.steady_after=20]
    what: distance follower starting beyond d_target, constant speed
    thesis: "3.2.2, Figure 3.4a: stays at ~2.5 m"
    regression: deterministic
  - id: eight_distance_far.hysteresis
    scenario: scenarios/eight_distance_far.yaml
    set: [robots.follower.controller.speed_control=hysteresis, metrics.steady_after=20]
    what: distance follower starting beyond d_target, hysteresis
    thesis: "3.2.2, Figure 3.4b: catches up and holds 2 m"
    regression: deterministic
  # 3.3.2: offset follower, O = (1 m, 1 m).
  - id: eight_offset
    scenario: scenarios/eight_offset.yaml
    what: offset follower, O = (1 m, 1 m)
    thesis: "3.3.2, Figures 3.9, 3.10 and 3.11"
    regression: ensemble
  - id: eight_offset.no_safety
    scenario: scenarios/eight_offset.yaml
    set: [robots.follower.controller.safety=false]
    what: offset follower without the safety check, shipped start
    thesis: "3.3.2, Algorithm 2 without its first branch"
    reproduce: false
    regression: ensemble
  # The safety check, from a start in the leader's way: from the shipped start the two never
  # come within the 0.5 m margin, so the rule never acts.
  - id: eight_offset.blocked
    scenario: scenarios/eight_offset.yaml
    set: ["robots.follower.start=[0.0, -0.4, 0.785]"]
    what: offset follower starting in the leader's way, safety check on
    thesis: "3.3.1, the safetyMargin of Algorithm 2: the follower waits"
  - id: eight_offset.blocked.no_safety
    scenario: scenarios/eight_offset.yaml
    set: ["robots.follower.start=[0.0, -0.4, 0.785]", robots.follower.controller.safety=false]
    what: offset follower starting in the leader's way, safety=false
    thesis: "3.3.1: without the safety check the robots come within 0.1 m"
  # 3.3.2 from the thesis's own start P(0,0), and on an Eight of R = 1.0 m: where the thesis's two
  # offset-follower observations (the wait at the 300 deg curve, within 0.1 m without the safety
  # check) appear (experiments/radius.yaml sweeps the radius between).
  - id: eight_offset_origin
    scenario: scenarios/eight_offset_origin.yaml
    what: offset follower from the thesis's start P(0,0), R = 1.5 m
    thesis: "3.3.2: the follower waits for the leader at the 300 deg curve"
    regression: ensemble
  - id: eight_offset_r1
    scenario: scenarios/eight_offset_r1.yaml
    what: offset follower on an Eight of R = 1.0 m
    thesis: "3.3.2: the follower waits for the leader at the 300 deg curve"
    regression: ensemble
  - id: eight_offset_r1.no_safety
    scenario: scenarios/eight_offset_r1.yaml
    set: [robots.follower.controller.safety=false]
    what: offset follower on an Eight of R = 1.0 m, safety=false
    thesis: "3.3.2: without the safety check the robots come within 0.1 m"
    regression: ensemble
  # 3.2.2 / 3.3.2 with AMCL.
  - id: eight_distance_amcl.constant
    scenario: scenarios/eight_distance_amcl.yaml
    set: [robots.follower.controller.speed_control=constant]
    what: distance follower on AMCL, constant speed
    thesis: "3.2.2, Figures 3.5a and 3.6; (3.5) error 0.074 m"
    regression: ensemble
  - id: eight_distance_amcl.hysteresis
    scenario: scenarios/eight_distance_amcl.yaml
    set: [robots.follower.controller.speed_control=hysteresis]
    what: distance follower on AMCL, hysteresis
    thesis: "3.2.2, Figures 3.5b and 3.6; (3.5) error 0.098 m"
    regression: ensemble
  - id: eight_offset_amcl
    scenario: scenarios/eight_offset_amcl.yaml
    what: offset follower on AMCL
    thesis: "3.3.2, Figures 3.12 and 3.13"
    regression: ensemble
  # The headMargin study's smallest working value as a regression case (the sweep itself is too
  # chaotic to hold as one trajectory per point).
  - id: eight_offset.head_margin_0.25
    scenario: scenarios/eight_offset.yaml
    set: [robots.follower.controller.head_margin=0.25]
    what: offset follower with the thesis's smallest working headMargin
    thesis: "3.3.2 variable optimisation: smallest working value 0.25 m"
    reproduce: false
    regression: ensemble
  # Odometry vs AMCL on one robot (the thesis assumes AMCL's error <= 10 cm).
  - id: eight_single
    scenario: scenarios/eight_single.yaml
    what: one robot on the Eight, odometry
    thesis: "Figure 3.1 (the Eight); 2.3, dead reckoning drifts"
    regression: deterministic
  - id: eight_single_amcl
    scenario: scenarios/eight_single_amcl.yaml
    what: one robot on the Eight, AMCL
    thesis: "2.3 and 3.2.2: AMCL error assumed <= 0.10 m"
    regression: ensemble
sweeps:
  # 3.3.2: headMargin from 0.40 m down to 0.10 m in 5 cm steps, 10 seeds (70 runs).
  - id: headmargin
    experiment: experiments/headmargin.yaml
    what: headMargin 0.40 -> 0.10 m, 7 values x 10 seeds
    thesis: "3.3.2 variable optimisation, Figures 3.14 and 3.15: smallest working value 0.25 m"
    plots:
      x: robots.follower.controller.head_margin
      y: [follower/formation_error_mean, follower/distance_error_rms, follower/time_in_formation,
          follower/min_separation, follower/wait_time]
  # The radius at which the thesis's offset-follower effects appear (issue 10, item 7).
  - id: radius
    experiment: experiments/radius.yaml
    what: Eight radius 0.9 -> 1.6 m x safety on/off x two starts, 10 seeds
    thesis: "3.3.2: the wait at the 300 deg curve and the 0.1 m approach; the thesis gives no radius"
    plots:
      x: robots.leader.path.radius
      y: [follower/wait_time_steady, follower/min_separation_steady, follower/formation_error_mean]
  # The thesis's explanation of its 25 cm limit under formsim's end-of-path model.
  - id: headmargin_goal
    experiment: experiments/headmargin_goal.yaml
    what: headMargin sweep with a ROS-like goal tolerance (end / wait, 0.05 / 0.25 m)
    thesis: "3.3.2 variable optimisation: the limit blamed on the path library"
    plots:
      x: robots.follower.controller.head_margin
      y: [follower/formation_error_mean, follower/time_to_formation]
