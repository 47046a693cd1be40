# expect: key 'robots.b.controller.second': missing required value
# line: 12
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
      l1_target: 1
