# expect: key 'robots.b.controller.psi_target': out of range: must be in [-3.14159, 3.14159], got 4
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
      psi_target: 4
