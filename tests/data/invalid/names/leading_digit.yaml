# expect: the robot name '1r' does not start with a letter or '_'
# line: 4
robots:
  1r:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
