# expect: key 'robots.r.1': the robot name 'r.1' contains '.'
# line: 4
robots:
  r.1:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
