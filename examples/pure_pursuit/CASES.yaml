# Regression cases for the pure_pursuit plugin: `formsim regress CASES.yaml` (README.md here,
# docs/regression.md). Paths are relative to this file; the scenario loads build/pure_pursuit.so.
baselines: baselines
# Tolerance rules, first match wins: the whole tolerance of a deterministic value, the floor of
# an ensemble statistic's (whose own is k SE sqrt(2)).
tolerances:
  - {name: count, metric: collisions, kind: abs, tol: 0, why: "any contact is a change"}
  - {name: final, metric: odometry_error_final, kind: abs, tol: 0.001,
     why: "end value of a random walk; 1 mm"}
  - {name: max, metric: "*_max", kind: rel, tol: 0.001, why: "single worst sample"}
  - {name: mean, metric: "*", kind: rel, tol: 0.0001, why: "averaged error or length"}
ensemble: {members: 20, k: 4, quantiles: [0.1, 0.5, 0.9], start_jitter: 1.0e-4}
cases:
  # Steered on the true pose: a stable closed loop, one run compared tightly.
  - id: eight_truth
    what: pure pursuit on the Eight, true pose
    scenario: eight_pure_pursuit.yaml
    mode: deterministic
  # Steered on noisy odometry: the seed draws the encoder noise, so the metrics are a
  # distribution; compared as an ensemble of 20 seeds.
  - id: eight_odometry
    what: pure pursuit on the Eight, odometry
    scenario: eight_pure_pursuit.yaml
    set: [robots.solo.localization=odometry]
    mode: ensemble
