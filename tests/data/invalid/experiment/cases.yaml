# Experiment cases: formsim runs in a fresh folder {tmp}; see docs/testing.md.
- name: base_is_directory
  files:
    x.yaml: |
      base: .
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:1:'
  - key 'base'
  - is a directory, not a file
  absent:
  - '{tmp}/out.h5'
- name: base_missing
  files:
    x.yaml: |
      base: nothing.yaml
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:1:'
  - key 'base'
  - not found
  absent:
  - '{tmp}/out.h5'
- name: base_empty
  files:
    x.yaml: |
      base: ''
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - key 'base'
  - missing required base
  absent:
  - '{tmp}/out.h5'
- name: experiment_is_directory
  files:
    x.yaml: |
      base: s.yaml
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - experiment file is a directory, not a file
  absent:
  - '{tmp}/out.h5'
- name: duplicate_top_key
  files:
    x.yaml: |
      base: s.yaml
      seeds: 2
      seeds: 3
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:3:'
  - 'key ''seeds'': duplicate key: also given at line 2'
  absent:
  - '{tmp}/out.h5'
- name: duplicate_swept_key
  files:
    x.yaml: |
      base: s.yaml
      sweep:
        grid:
          duration: [1, 2]
          duration: [3]
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:5:'
  - 'key ''sweep.grid.duration'': duplicate key'
  absent:
  - '{tmp}/out.h5'
- name: duplicate_key_in_base
  files:
    x.yaml: |
      base: s.yaml
    s.yaml: |
      duration: 1
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 's.yaml:2:'
  - 'key ''duration'': duplicate key: also given at line 1'
  absent:
  - '{tmp}/out.h5'
- name: seeds_negative
  files:
    x.yaml: |
      base: s.yaml
      seeds: -1
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:2:'
  - key 'seeds'
  - expected a count >= 1
  absent:
  - '{tmp}/out.h5'
- name: seeds_zero
  files:
    x.yaml: |
      base: s.yaml
      seeds: 0
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:2:'
  - key 'seeds'
  absent:
  - '{tmp}/out.h5'
- name: seeds_nan
  files:
    x.yaml: |
      base: s.yaml
      seeds: .nan
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:2:'
  - key 'seeds'
  absent:
  - '{tmp}/out.h5'
- name: seeds_inf
  files:
    x.yaml: |
      base: s.yaml
      seeds: .inf
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:2:'
  - key 'seeds'
  absent:
  - '{tmp}/out.h5'
- name: seeds_too_many
  files:
    x.yaml: |
      base: s.yaml
      seeds: 100000000
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:2:'
  - 'key ''seeds'': more than 10^7 seeds'
  absent:
  - '{tmp}/out.h5'
- name: seeds_fraction
  files:
    x.yaml: |
      base: s.yaml
      seeds: 2.5
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:2:'
  - key 'seeds'
  absent:
  - '{tmp}/out.h5'
- name: seed_list_negative
  files:
    x.yaml: |
      base: s.yaml
      seeds: [1, -3]
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:2:'
  - key 'seeds'
  - non-negative integer seed
  absent:
  - '{tmp}/out.h5'
- name: seed_list_twice
  files:
    x.yaml: |
      base: s.yaml
      seeds: [4, 4]
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:2:'
  - seed 4 is listed twice
  absent:
  - '{tmp}/out.h5'
- name: range_step_zero
  files:
    x.yaml: |
      base: s.yaml
      sweep:
        grid:
          duration: {start: 1, stop: 2, step: 0}
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:4:'
  - key 'sweep.grid.duration.step'
  absent:
  - '{tmp}/out.h5'
- name: range_start_nan
  files:
    x.yaml: |
      base: s.yaml
      sweep:
        grid:
          duration: {start: .nan, stop: 2, step: 1}
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:4:'
  - key 'sweep.grid.duration
  absent:
  - '{tmp}/out.h5'
- name: range_stop_inf
  files:
    x.yaml: |
      base: s.yaml
      sweep:
        grid:
          duration: {start: 1, stop: .inf, step: 1}
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:4:'
  - key 'sweep.grid.duration
  absent:
  - '{tmp}/out.h5'
- name: range_too_many
  files:
    x.yaml: |
      base: s.yaml
      sweep:
        grid:
          duration: {start: 0, stop: 1e9, step: 1}
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:4:'
  - key 'sweep.grid.duration
  absent:
  - '{tmp}/out.h5'
- name: swept_start_huge
  files:
    x.yaml: |
      base: s.yaml
      sweep:
        grid:
          robots.solo.start: [[0, 0, 0], [1e300, 0, 0]]
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:4:'
  - robots.solo.start
  - out of range
  absent:
  - '{tmp}/out.h5'
- name: swept_start_in_box
  files:
    x.yaml: |
      base: s.yaml
      sweep:
        grid:
          robots.solo.start: [[0, 0, 0], [5, 5, 0]]
    s.yaml: |
      world:
        boxes: [{center: [5, 5], size: [1, 1]}]
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:4:'
  - robots.solo.start
  - inside or against world.boxes[0]
  absent:
  - '{tmp}/out.h5'
- name: set_value_nan
  files:
    x.yaml: |
      base: s.yaml
      set:
        duration: .nan
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:3:'
  - duration
  - must be finite
  absent:
  - '{tmp}/out.h5'
- name: timeout_nan
  files:
    x.yaml: |
      base: s.yaml
      break: {timeout: .nan}
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:2:'
  - 'key ''break.timeout'': must be finite'
  absent:
  - '{tmp}/out.h5'
- name: bound_below_inf
  files:
    x.yaml: |
      base: s.yaml
      break:
        metrics: [{metric: solo/distance_travelled, below: .inf}]
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'x.yaml:3:'
  - must be finite
  absent:
  - '{tmp}/out.h5'
- name: map_unknown_key_strict
  files:
    x.yaml: |
      base: s.yaml
    s.yaml: |
      world: {map: m.yaml}
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
      colour: red
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - sweep
  - --strict
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'm.yaml:7: key ''colour'': unknown map key'
  absent:
  - '{tmp}/out.h5'
- name: validate_experiment_base_directory
  files:
    x.yaml: |
      base: .
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  - --force
  expect:
  - key 'base'
  - is a directory
  absent:
  - '{tmp}/out.h5'
- name: set_value_with_duplicate_key
  files:
    x.yaml: |
      base: s.yaml
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - validate
  - '{tmp}/s.yaml'
  - --set
  - 'robots.solo.start={"x": 1, "x": 2}'
  expect:
  - '--set: key ''robots.solo.start.x'': duplicate key'
  absent:
  - '{tmp}/out.h5'
- name: sweep_set_with_duplicate_key
  files:
    x.yaml: |
      base: s.yaml
    s.yaml: |
      duration: 1
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: giovanni}
  args:
  - sweep
  - '{tmp}/x.yaml'
  - -q
  - -o
  - '{tmp}/out.h5'
  - --set
  - 'robots.solo.start={"x": 1, "x": 2}'
  expect:
  - duplicate key
  absent:
  - '{tmp}/out.h5'
