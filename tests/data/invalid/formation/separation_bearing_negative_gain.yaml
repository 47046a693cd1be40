# expect: key 'robots.b.controller.k_l': out of range: must be in (0, 50], got -1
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
      k_l: -1
