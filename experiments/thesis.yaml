# The thesis's runs, written once. scripts/reproduce.sh runs every entry with `reproduce: true`
# (the default) into OUTDIR/<id>.h5, analysis/report.py reads those files by the same ids, and
# every entry with a `regression:` family is a regression case (tests/regression/compare.py,
# baseline tests/regression/baselines/<id>.csv). Read by scripts/thesis_runs.py, which checks
# the fields below; docs/regression.md and docs/guide.md ("Reproducing the thesis") explain it.
#
# Fields of a run:   id, scenario (path from the top of the checkout), set (--set overrides),
#                    seed (optional, else the scenario's), what (one line), thesis (the section,
#                    figure or number it reproduces), reproduce (default true), regression
#                    (tolerance family, absent when the run is no regression case).
# Fields of a sweep: the same with experiment instead of scenario, seeds (optional, --seeds N)
#                    and plots (x parameter and y metrics that reproduce.sh draws).
# Tolerance families: `closed_loop` (steered on truth or odometry: tight rules) and `amcl` (a
# particle filter in the loop: only the level is guarded). tests/regression/tolerances.yaml
# selects the AMCL rules by the glob *amcl* on the id, so the id of an `amcl` case contains "amcl"
# and no other id does (thesis_runs.py checks this).
runs:
  # 3.2.2: distance follower from P(0,0), both speed variants.
  - id: eight_distance.constant
    scenario: scenarios/eight_distance.yaml
    set: [robots.follower.controller.speed_control=constant]
    what: distance follower from P(0,0), constant speed
    thesis: "3.2.2, Figures 3.2 and 3.3; (3.5) error 0.137 m"
    regression: closed_loop
  - id: eight_distance.hysteresis
    scenario: scenarios/eight_distance.yaml
    set: [robots.follower.controller.speed_control=hysteresis]
    what: distance follower from P(0,0), speed controller with hysteresis
    thesis: "3.2.2, Figures 3.2 and 3.3; (3.5) error 0.133 m"
    regression: closed_loop
  # 3.2.2: start farther than d_target; the steady part from t = 20 s.
  - id: eight_distance_far.constant
    scenario: scenarios/eight_distance_far.yaml
    set: [robots.follower.controller.speed_control=constant, metrics.steady_after=20]
    what: distance follower starting beyond d_target, constant speed
    thesis: "3.2.2, Figure 3.4a: stays at ~2.5 m"
    regression: closed_loop
  - id: eight_distance_far.hysteresis
    scenario: scenarios/eight_distance_far.yaml
    set: [robots.follower.controller.speed_control=hysteresis, metrics.steady_after=20]
    what: distance follower starting beyond d_target, hysteresis
    thesis: "3.2.2, Figure 3.4b: catches up and holds 2 m"
    regression: closed_loop
  # 3.3.2: offset follower, O = (1 m, 1 m).
  - id: eight_offset
    scenario: scenarios/eight_offset.yaml
    what: offset follower, O = (1 m, 1 m)
    thesis: "3.3.2, Figures 3.9, 3.10 and 3.11"
    regression: closed_loop
  - id: eight_offset.no_safety
    scenario: scenarios/eight_offset.yaml
    set: [robots.follower.controller.safety=false]
    what: offset follower without the safety check, shipped start
    thesis: "3.3.2, Algorithm 2 without its first branch"
    reproduce: false
    regression: closed_loop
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
  # 3.2.2 / 3.3.2 with AMCL.
  - id: eight_distance_amcl.constant
    scenario: scenarios/eight_distance_amcl.yaml
    set: [robots.follower.controller.speed_control=constant]
    what: distance follower on AMCL, constant speed
    thesis: "3.2.2, Figures 3.5a and 3.6; (3.5) error 0.074 m"
    regression: amcl
  - id: eight_distance_amcl.hysteresis
    scenario: scenarios/eight_distance_amcl.yaml
    set: [robots.follower.controller.speed_control=hysteresis]
    what: distance follower on AMCL, hysteresis
    thesis: "3.2.2, Figures 3.5b and 3.6; (3.5) error 0.098 m"
    regression: amcl
  - id: eight_offset_amcl
    scenario: scenarios/eight_offset_amcl.yaml
    what: offset follower on AMCL
    thesis: "3.3.2, Figures 3.12 and 3.13"
    regression: amcl
  # Odometry vs AMCL on one robot (the thesis assumes AMCL's error <= 10 cm).
  - id: eight_single
    scenario: scenarios/eight_single.yaml
    what: one robot on the Eight, odometry
    thesis: "Figure 3.1 (the Eight); 2.3, dead reckoning drifts"
    regression: closed_loop
  - id: eight_single_amcl
    scenario: scenarios/eight_single_amcl.yaml
    what: one robot on the Eight, AMCL
    thesis: "2.3 and 3.2.2: AMCL error assumed <= 0.10 m"
    regression: amcl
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
  # The same study reduced to 2 seeds (14 runs) as a regression case.
  - id: headmargin.seeds2
    experiment: experiments/headmargin.yaml
    seeds: 2
    what: headMargin 0.40 -> 0.10 m, 7 values x 2 seeds
    thesis: "3.3.2 variable optimisation (reduced)"
    reproduce: false
    regression: closed_loop
