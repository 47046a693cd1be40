# expect: key 'robots.b.controller.min_sine': out of range: must be in (0, 1], got 0
# line: 14
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    leader: a
    controller:
      type: separation_separation
      second: a
      min_sine: 0
