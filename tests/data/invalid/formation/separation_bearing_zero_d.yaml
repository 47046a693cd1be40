# expect: key 'robots.b.controller.d': out of range: must be in (0, 5], got 0
# line: 13
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    leader: a
    controller:
      type: separation_bearing
      d: 0
