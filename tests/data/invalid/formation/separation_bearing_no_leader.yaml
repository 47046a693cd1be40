# expect: key 'robots.b.leader': controller 'separation_bearing' needs a leader
# line: 9
robots:
  a:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
  b:
    start: [-1, 0, 0]
    controller:
      type: separation_bearing
      l_target: 1
