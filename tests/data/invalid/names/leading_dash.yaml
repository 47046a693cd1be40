# expect: the robot name '-r' does not start with a letter or '_'
# line: 4
robots:
  '-r':
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
