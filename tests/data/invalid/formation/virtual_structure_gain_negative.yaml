# expect: key 'robots.b.controller.k_y': out of range: must be in (0, 500], got -4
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
      type: virtual_structure
      k_y: -4
