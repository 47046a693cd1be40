# The regression cases: every canonical scenario (and its thesis variants) and one small sweep.
# Each case is run fresh by compare.py and its metrics compared with baselines/<id>.csv.
# Paths are relative to the top of the checkout. docs/regression.md explains the policy.
runs:
  - id: eight_single
    scenario: scenarios/eight_single.yaml
  - id: eight_single_amcl
    scenario: scenarios/eight_single_amcl.yaml
  - id: eight_distance.constant
    scenario: scenarios/eight_distance.yaml
    set: [robots.follower.controller.speed_control=constant]
  - id: eight_distance.hysteresis
    scenario: scenarios/eight_distance.yaml
    set: [robots.follower.controller.speed_control=hysteresis]
  - id: eight_distance_far.constant
    scenario: scenarios/eight_distance_far.yaml
    set: [robots.follower.controller.speed_control=constant, metrics.steady_after=20]
  - id: eight_distance_far.hysteresis
    scenario: scenarios/eight_distance_far.yaml
    set: [robots.follower.controller.speed_control=hysteresis, metrics.steady_after=20]
  - id: eight_offset
    scenario: scenarios/eight_offset.yaml
  - id: eight_offset.no_safety
    scenario: scenarios/eight_offset.yaml
    set: [robots.follower.controller.safety=false]
  - id: eight_distance_amcl.constant
    scenario: scenarios/eight_distance_amcl.yaml
    set: [robots.follower.controller.speed_control=constant]
  - id: eight_distance_amcl.hysteresis
    scenario: scenarios/eight_distance_amcl.yaml
    set: [robots.follower.controller.speed_control=hysteresis]
  - id: eight_offset_amcl
    scenario: scenarios/eight_offset_amcl.yaml
sweeps:
  # The thesis's headMargin study, reduced to 2 seeds: 7 values x 2 seeds = 14 runs.
  - id: headmargin.seeds2
    experiment: experiments/headmargin.yaml
    args: [--seeds, "2"]
