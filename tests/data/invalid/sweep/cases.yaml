# Sweep cases (docs/batch.md): expansion bounds and run-isolation flags; formsim runs in {tmp}.
- name: seeds_above_1e7
  files: {x.yaml: "base: {src}/scenarios/eight_single.yaml\nseeds: 10000001\n"}
  args: [sweep, "{tmp}/x.yaml", -o, "{tmp}/out.h5"]
  expect: ["x.yaml:2:", "seeds", "more than 10^7 seeds"]
  absent: ["{tmp}/out.h5", "{tmp}/out.h5.journal"]
- name: too_many_combinations
  files:
    x.yaml: |
      base: {src}/scenarios/eight_single.yaml
      sweep:
        grid:
          robots.solo.controller.speed: {start: 0.001, stop: 1, step: 0.001}
          robots.solo.controller.h: {start: 0.001, stop: 1, step: 0.001}
  args: [sweep, "{tmp}/x.yaml", -o, "{tmp}/out.h5"]
  expect: ["x.yaml:5:", "sweep.grid.robots.solo.controller.h", "more than 10^5 parameter combinations"]
  absent: ["{tmp}/out.h5", "{tmp}/out.h5.journal"]
  timeout: 30
- name: too_many_runs
  files:
    x.yaml: |
      base: {src}/scenarios/eight_single.yaml
      sweep:
        grid:
          robots.solo.controller.speed: {start: 0.01, stop: 2, step: 0.01}
      seeds: 10000000
  args: [sweep, "{tmp}/x.yaml", -o, "{tmp}/out.h5"]
  expect: ["x.yaml:5:", "seeds", "more than 10^9 runs"]
  absent: ["{tmp}/out.h5", "{tmp}/out.h5.journal"]
  timeout: 30
- name: seeds_flag_above_1e7
  args: [sweep, "{src}/experiments/smoke.yaml", --seeds, "10000001", -o, "{tmp}/out.h5"]
  expect: ["--seeds", "1 to 10^7"]
  absent: ["{tmp}/out.h5"]
- name: memory_limit_without_isolate
  args: [sweep, "{src}/experiments/smoke.yaml", --memory-limit, "512", -o, "{tmp}/out.h5"]
  expect: ["--memory-limit", "needs --isolate"]
  absent: ["{tmp}/out.h5", "{tmp}/out.h5.journal"]
- name: memory_limit_negative
  args: [sweep, "{src}/experiments/smoke.yaml", --isolate, --memory-limit, "-1", -o, "{tmp}/out.h5"]
  expect: ["--memory-limit", "'-1'", "0 (none) to 10^6"]
  absent: ["{tmp}/out.h5"]
- name: memory_limit_not_a_number
  args: [sweep, "{src}/experiments/smoke.yaml", --isolate, --memory-limit, "1G", -o, "{tmp}/out.h5"]
  expect: ["--memory-limit", "'1G'"]
  absent: ["{tmp}/out.h5"]
- name: time_limit_nan
  args: [sweep, "{src}/experiments/smoke.yaml", --time-limit, nan, -o, "{tmp}/out.h5"]
  expect: ["--time-limit", "'nan'", "0 (none) to 1e9"]
  absent: ["{tmp}/out.h5"]
- name: time_limit_negative
  args: [sweep, "{src}/experiments/smoke.yaml", --time-limit, "-1", -o, "{tmp}/out.h5"]
  expect: ["--time-limit", "'-1'"]
  absent: ["{tmp}/out.h5"]
- name: time_limit_inf
  args: [sweep, "{src}/experiments/smoke.yaml", --time-limit, inf, -o, "{tmp}/out.h5"]
  expect: ["--time-limit", "'inf'"]
  absent: ["{tmp}/out.h5"]
