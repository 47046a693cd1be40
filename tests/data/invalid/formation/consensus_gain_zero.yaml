# expect: key 'robots.b.controller.k': out of range: must be in (0, 20], got 0
# line: 13
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    controller:
      type: consensus
      neighbours: a
      k: 0
