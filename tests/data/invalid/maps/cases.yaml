# ROS map YAML cases: formsim runs in a fresh folder {tmp}; see docs/testing.md.
- name: origin_x_nan
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [.nan, 0, 0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:3:'
  - 'key ''origin[0]'': must be finite'
- name: origin_y_inf
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [0, .inf, 0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:3:'
  - 'key ''origin[1]'': must be finite'
- name: origin_x_minus_inf
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-.inf, 0, 0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:3:'
  - 'key ''origin[0]'': must be finite'
- name: origin_yaw_inf
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [0, 0, .inf]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:3:'
  - 'key ''origin[2]'': must be finite'
- name: origin_yaw_nan
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [0, 0, .NaN]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:3:'
  - 'key ''origin[2]'': must be finite'
- name: origin_x_huge
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [1e300, 0, 0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:3:'
  - 'key ''origin[0]'': out of range: must be in [-10000, 10000] m'
- name: origin_yaw_huge
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [0, 0, 1e9]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:3:'
  - 'key ''origin[2]'': out of range'
- name: origin_short
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [0, 0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:3:'
  - 'key ''origin'': expected [x, y, yaw]'
- name: origin_text
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [a, 0, 0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:3:'
  - 'key ''origin[0]'': expected a number'
- name: resolution_nan
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: .nan
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:2:'
  - 'key ''resolution'': must be finite'
- name: resolution_inf
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: .inf
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:2:'
  - 'key ''resolution'': must be finite'
- name: resolution_zero
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:2:'
  - 'key ''resolution'': out of range'
- name: resolution_negative
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: -0.05
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:2:'
  - 'key ''resolution'': out of range'
- name: resolution_tiny
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 1e-300
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:2:'
  - 'key ''resolution'': out of range'
- name: resolution_list
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: [1, 2]
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:2:'
  - 'key ''resolution'': expected a number'
- name: occupied_thresh_nan
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: .nan
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:5:'
  - 'key ''occupied_thresh'': must be finite'
- name: occupied_thresh_above_one
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 1.5
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:5:'
  - 'key ''occupied_thresh'': out of range'
- name: free_thresh_negative
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: -0.1
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:6:'
  - 'key ''free_thresh'': out of range'
- name: free_thresh_above_occupied
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.9
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:6:'
  - 'key ''free_thresh'': must be in [0, occupied_thresh]'
- name: negate_five
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 5
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:4:'
  - 'key ''negate'': expected 0, 1, true or false'
- name: image_list
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: [a]
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:1:'
  - 'key ''image'': expected a file name'
- name: image_missing
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: nothing.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:1:'
  - 'key ''image'': image file'
- name: image_directory
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: .
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - 'm.yaml:1:'
  - is a directory, not a file
- name: mode_unknown
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
      mode: fancy
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 'm.yaml:7:'
  - 'key ''mode'': must be trinary, scale or raw'
- name: missing_resolution
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 'm.yaml:1:'
  - 'key ''resolution'': missing required key'
- name: duplicate_key
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
      resolution: 1.0
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 'm.yaml:7:'
  - 'key ''resolution'': duplicate key: also given at line 2'
- name: not_a_mapping
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      - a
      - b
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 'm.yaml:1:'
  - must be a YAML map
- name: syntax_error
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: [m.pgm
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - m.yaml
  - YAML syntax error
- name: unknown_key_warns
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
      resolutoin: 1
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  exit: 0
  expect:
  - 'warning: '
  - 'm.yaml:7: key ''resolutoin'': unknown map key (did you mean ''resolution''?)'
  - 's.yaml: ok'
- name: unknown_key_strict
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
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
  - validate
  - --strict
  - '{tmp}/s.yaml'
  expect:
  - 'm.yaml:7: key ''colour'': unknown map key'
- name: unknown_key_strict_run
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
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
  - run
  - --strict
  - '{tmp}/s.yaml'
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'm.yaml:7: key ''colour'': unknown map key'
  absent:
  - '{tmp}/out.h5'
- name: no_free_cell
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      0 0 0 0
      0 0 0 0
      0 0 0 0
      0 0 0 0
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - has no free cell
- name: start_outside_map
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [3, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:5:'
  - key 'robots.solo.start'
  - outside the map
- name: start_on_occupied_cells
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 0 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:5:'
  - key 'robots.solo.start'
  - on occupied cells of the map
- name: map_beyond_world
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [5, 5, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 1000
      origin: [9000, 9000, 0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 'm.yaml:1:'
  - 'key ''image'': the map reaches'
  - beyond the world's coordinates
- name: map_is_directory_in_run
  files:
    s.yaml: |
      world:
        map: .
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - run
  - '{tmp}/s.yaml'
  - -o
  - '{tmp}/out.h5'
  expect:
  - 's.yaml:2:'
  - is a directory, not a file
  absent:
  - '{tmp}/out.h5'
- name: scenario_is_directory
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-0.5, -0.5, 0.0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}'
  expect:
  - '{tmp}'
  - scenario file is a directory, not a file
- name: laser_origin_minus_inf_run
  files:
    s.yaml: |
      world:
        map: m.yaml
      robots:
        solo:
          start: [0, 0, 0]
          laser: {}
          path: {type: line}
          controller: {type: leader}
    m.yaml: |
      image: m.pgm
      resolution: 0.25
      origin: [-.inf, 0, 0]
      negate: 0
      occupied_thresh: 0.65
      free_thresh: 0.196
    m.pgm: |
      P2
      4 4
      255
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - run
  - '{tmp}/s.yaml'
  - --set
  - duration=1
  - -o
  - '{tmp}/out.h5'
  expect:
  - 'key ''origin[0]'': must be finite'
  absent:
  - '{tmp}/out.h5'
