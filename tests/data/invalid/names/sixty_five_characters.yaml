# expect: the robot name is 65 characters long
# line: 4
robots:
  rrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrrr:
    start: [0, 0, 0]
    path: {type: line}
    controller: {type: leader}
