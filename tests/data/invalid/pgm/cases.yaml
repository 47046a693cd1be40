# PGM image cases: formsim runs in a fresh folder {tmp}; see docs/testing.md.
- name: huge_header_p5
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
      P5
      1000000000 1000000000
      255
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - 'm.pgm:3:'
  - more than the 40000000 cells
  timeout: 20
- name: header_1e6_by_1e7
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
      P5
      1000000 10000000
      255
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - more than the 40000000 cells
  timeout: 20
- name: width_overflows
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
      P5
      99999999999 10
      255
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - bad PGM header
  timeout: 20
- name: p2_30_bytes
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
      5000 5000
      255
      0 0 0 0 0 0
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - 'truncated PGM data: the header says 5000 x 5000 pixels'
  timeout: 20
- name: p5_truncated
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
    m.pgm: |-
      P5
      100 100
      255
      abcdef
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - truncated PGM data
  timeout: 20
- name: p5_16bit_truncated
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
    m.pgm: |-
      P5
      10 10
      65535
      aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - truncated PGM data
  timeout: 20
- name: maxval_zero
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
      2 2
      0
      0 0 0 0
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - bad PGM header
  timeout: 20
- name: maxval_too_big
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
      2 2
      70000
      0 0 0 0
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - bad PGM header
  timeout: 20
- name: negative_width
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
      -2 2
      255
      0 0 0 0
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - bad PGM header
  timeout: 20
- name: zero_height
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
      2 0
      255
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - bad PGM header
  timeout: 20
- name: bad_magic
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
      P6
      2 2
      255
      0 0 0 0
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - 'm.pgm:1:'
  - not a PGM file
  timeout: 20
- name: empty_file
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
    m.pgm: ''
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - not a PGM file
  timeout: 20
- name: sample_above_maxval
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
      2 2
      100
      0 0 200 0
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - PGM sample above maxval
  timeout: 20
- name: sample_not_a_number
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
      2 2
      255
      0 x 0 0
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - truncated PGM data
  timeout: 20
- name: p2_truncated_samples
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
      3 3
      255
      0 0 0 0 0 0 0 0
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - 'truncated PGM data: the header says 3 x 3'
  timeout: 20
- name: comment_hides_header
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
      # width and height follow
      #2 2
      255
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - 'm.pgm:5:'
  - bad PGM header
  timeout: 20
- name: no_data_after_maxval_p5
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
    m.pgm: |-
      P5
      1 1
      255
  args:
  - validate
  - '{tmp}/s.yaml'
  expect:
  - 's.yaml:2:'
  - key 'world.map'
  - m.pgm
  - truncated PGM data
  timeout: 20
- name: comments_everywhere_ok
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
      # a comment
      4 # width
      # another
      4
      255 # maxval
      254 254 254 254
      254 254 254 254
      254 254 254 254
      254 254 254 254
  args:
  - validate
  - '{tmp}/s.yaml'
  exit: 0
  expect:
  - 's.yaml: ok'
