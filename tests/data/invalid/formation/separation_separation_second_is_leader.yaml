# expect: key 'robots.b.controller.second': must differ from the leader 'a'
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
      type: separation_separation
      second: a
