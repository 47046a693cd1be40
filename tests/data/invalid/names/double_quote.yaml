# expect: the robot name 'q"x' contains '"'
# line: 4
robots:
  'q"x':
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
