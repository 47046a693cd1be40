# Tolerance rules of formsim regress (cases.yaml), first match wins. `case` and `metric` are
# shell-style globs over the case id and the metric name; kind is abs (|a - b| <= tol) or rel
# (|a - b| <= tol * |baseline|). A rule is the whole tolerance of a deterministic case's value and
# the floor of an ensemble statistic's (whose tolerance is k SE sqrt(2), docs/regression.md).
# The numbers come from perturbation runs (docs/regression.md, "How the tolerances were chosen"):
# formsim is bit-deterministic, so a tolerance only decides how large a numeric change may be
# before a human must look at it and rewrite the baseline.
rules:
  # Floors of ensemble statistics (`mode: ensemble` rules apply to ensemble cases only).
  - {name: ensemble_final, mode: ensemble, metric: odometry_error_final, kind: abs, tol: 0.001,
     why: "end value of a random walk, 0.1 mm for a robot steered on truth; members differ by
     their end tick, so its median jumps between clusters: 1 mm"}
  - {name: ensemble_time, mode: ensemble, metric: "time_to_*", kind: abs, tol: 0.03,
     why: "a time on the tick grid (0.01 s): members that enter the band one or two ticks apart
     make a quantile jump by a tick while its order-statistic SE is a fraction of one: 3 ticks"}
  # Deterministic cases are steered on truth or odometry: a stable closed loop; a 1e-9 relative input change
  # moves averaged metrics by <= 5e-6, a 1e-3 change of a gain or speed by >= 1e-3.
  - {name: count, case: "*", metric: collisions, kind: abs, tol: 0,
     why: "integer contact count; any change is a change of behaviour"}
  - {name: robot_count, case: "*", metric: robot_collisions, kind: abs, tol: 0,
     why: "integer count of contacts with other robots; any change is a change of behaviour"}
  - {name: contact, case: "*", metric: contact_time, kind: abs, tol: 0.02,
     why: "contact duration (s); two ticks"}
  - {name: fraction, case: "*", metric: time_in_formation, kind: abs, tol: 0.005,
     why: "fraction of ticks in the band; half a percent"}
  - {name: wait, case: "*", metric: wait_time, kind: abs, tol: 0.05,
     why: "seconds stopped by the safety rule; five ticks"}
  - {name: separation, case: "*", metric: min_separation, kind: abs, tol: 0.001,
     why: "nearest approach (m); 1 mm"}
  - {name: final, case: "*", metric: odometry_error_final, kind: rel, tol: 0.05,
     why: "end value of a random walk; 1e-9 input change moves it 3e-3"}
  - {name: max, case: "*", metric: "*_max", kind: rel, tol: 0.001,
     why: "single worst sample; 1e-9 input change moves it <= 6e-6"}
  - {name: amplification, case: "*", metric: error_amplification, kind: rel, tol: 0.001,
     why: "ratio of two RMS errors"}
  - {name: mean, case: "*", metric: "*", kind: rel, tol: 0.0001,
     why: "averaged error or length; 1e-9 input change moves it <= 5e-6"}
