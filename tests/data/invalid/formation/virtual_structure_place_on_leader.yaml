# expect: key 'robots.b.controller.place': [0, 0] is the leader's own place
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
      place: [0, 0]
