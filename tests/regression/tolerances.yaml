# Tolerance rules of the regression baselines, first match wins. `case` and `metric` are
# shell-style globs over the case id (experiments/thesis.yaml) and the metric name; kind is abs
# (|a - b| <= tol) or rel (|a - b| <= tol * |baseline|) or exact (strings, e.g. a run's status).
# The numbers come from perturbation runs (docs/regression.md, "How the tolerances were chosen"):
# formsim is bit-deterministic, so a tolerance only decides how large a numeric change may be
# before a human must look at it and rewrite the baseline.
rules:
  - {name: status, case: "*", metric: status, kind: exact, tol: 0,
     why: "a run's ok/broken/failed verdict is the experiment's outcome"}
  # --- AMCL cases: the particle filter's resampling and cluster choices are discrete; a 1e-9
  # relative change of one input moves their metrics by up to 20 %, so only the level is guarded.
  - {name: amcl_count, case: "*amcl*", metric: collisions, kind: abs, tol: 1,
     why: "AMCL: contact count flips by one under 1e-9 input changes"}
  - {name: amcl_contact, case: "*amcl*", metric: contact_time, kind: abs, tol: 0.1,
     why: "AMCL: contact duration (s) is a few ticks of a grazing touch"}
  - {name: amcl_fraction, case: "*amcl*", metric: time_in_formation, kind: abs, tol: 0.15,
     why: "AMCL: offset follower hovers at the band edge; fraction jumps 0.1-0.2"}
  - {name: amcl_loc_max, case: "*amcl*", metric: localization_error_max, kind: abs, tol: 0.03,
     why: "AMCL: single worst sample (m); guards the <= 10 cm claim"}
  - {name: amcl_max, case: "*amcl*", metric: "*_max", kind: rel, tol: 0.5,
     why: "AMCL: single worst sample moves 30 % under 1e-9 input changes"}
  - {name: amcl_separation, case: "*amcl*", metric: min_separation, kind: abs, tol: 0.05,
     why: "AMCL: nearest approach (m) of two AMCL-steered robots"}
  - {name: amcl_travel, case: "*amcl*", metric: distance_travelled, kind: rel, tol: 0.05,
     why: "AMCL: path length; 1 % changes under 1e-9 input changes"}
  - {name: amcl_final, case: "*amcl*", metric: odometry_error_final, kind: rel, tol: 0.1,
     why: "AMCL: end value of a random walk; depends on the end tick"}
  - {name: amcl_heading, case: "*amcl*", metric: heading_error_rms, kind: rel, tol: 0.3,
     why: "AMCL: heading RMS moves 20 % under 1e-9 input changes"}
  - {name: amcl_mean, case: "*amcl*", metric: "*", kind: rel, tol: 0.3,
     why: "AMCL: averaged errors move up to 20 % under 1e-9 input changes"}
  # --- Cases steered on truth or odometry: a stable closed loop; a 1e-9 relative input change
  # moves averaged metrics by <= 5e-6, a 1e-3 change of a gain or speed by >= 1e-3.
  - {name: count, case: "*", metric: collisions, kind: abs, tol: 0,
     why: "integer contact count; any change is a change of behaviour"}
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
