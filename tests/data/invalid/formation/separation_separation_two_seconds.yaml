# expect: key 'robots.b.controller.second': names one robot, not several
# line: 17
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  c:
    start: [0, 2, 0]
    path: {type: line, from: [0, 2], to: [5, 2]}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    leader: a
    controller:
      type: separation_separation
      second: "c, a"
